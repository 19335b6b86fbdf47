#pragma once
// The kinetostatic commands over DDS (builds with both the daemon client and the kinetostatic model).
#include <memory>

#include "cmd_kinetostatic.hpp"
#include "dds_backend.hpp"

namespace contimo::cli {

//! Asks contimod (model MODEL_KINETOSTATIC). Throws std::runtime_error if the DDS entities cannot be created.
std::unique_ptr<KinetostaticBackend> make_dds_kinetostatic_backend(const DdsOptions& options);

}  // namespace contimo::cli
