#include "contimo_service/robot_snapshots.hpp"

#include <filesystem>
#include <unistd.h>

namespace contimo::service {

namespace fs = std::filesystem;

RobotSnapshots::~RobotSnapshots() {
  std::error_code ec;
  for (const auto& d : dirs_) fs::remove_all(d, ec);
}

std::string RobotSnapshots::take(const RobotSet& set) {
  const fs::path dir = fs::temp_directory_path() /
                       ("contimod-" + std::to_string(getpid()) + "-robots-" + std::to_string(next_++));
  std::error_code ec;
  fs::remove_all(dir, ec);  // a previous daemon with this pid
  fs::create_directories(dir);
  try {
    for (const auto& name : set.names()) {
      const fs::path source = set.find(name)->description().source;
      fs::copy_file(source, dir / source.filename());
    }
  } catch (...) {
    fs::remove_all(dir, ec);
    throw;
  }
  dirs_.push_back(dir.string());
  while (dirs_.size() > 2) {
    fs::remove_all(dirs_.front(), ec);
    dirs_.erase(dirs_.begin());
  }
  return dir.string();
}

}  // namespace contimo::service
