// Loads libcontimo-local-solvers.so on first use (local_solvers.hpp says why it is a module).
#include "local_solvers.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace contimo::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* module_name = "libcontimo-local-solvers.so";

//! Beside the program (the build tree), then the installed place (<prefix>/lib/contimo).
std::vector<fs::path> candidates() {
  std::error_code ec;
  const fs::path bin = fs::canonical("/proc/self/exe", ec).parent_path();
  return {bin / module_name, bin.parent_path() / "lib" / "contimo" / module_name};
}

const LocalSolverTable& table() {
  static std::once_flag once;
  static const LocalSolverTable* loaded = nullptr;
  static std::string error;
  std::call_once(once, [] {
    std::string tried;
    for (const fs::path& p : candidates()) {
      tried += (tried.empty() ? "" : ", ") + p.string();
      if (!fs::exists(p)) continue;
      void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept open for the rest of the process
      if (!handle) {
        error = std::string("cannot load ") + p.string() + ": " + dlerror();
        return;
      }
      using Entry = const LocalSolverTable* (*)();
      auto entry = reinterpret_cast<Entry>(dlsym(handle, local_solvers_symbol));
      const LocalSolverTable* t = entry ? entry() : nullptr;
      if (!t || t->version != local_solvers_version) {
        error = p.string() + " is not this build's module (reinstall contimo)";
        return;
      }
      loaded = t;
      return;
    }
    error = std::string("the local Ipopt/Ceres solvers (") + module_name + ") are not installed (looked at " + tried +
            "); without --local the daemon solves this";
  });
  if (!loaded) throw std::runtime_error(error);
  return *loaded;
}

}  // namespace

void load_local_solvers() { table(); }

ConstrainedIkResult local_constrained_ik(const RobotDescription& robot, const ConstrainedIkRequest& request) {
  return table().constrained_ik(robot, request);
}

CalibrationResult local_calibrate(const RobotDescription& nominal, const Measurements& data,
                                  const CalibrationOptions& options, const CalibrationProgress& progress) {
  return table().calibrate(nominal, data, options, progress);
}

}  // namespace contimo::cli
