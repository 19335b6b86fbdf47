#pragma once
// calibrate, backlash and evaluate by contimod (cmd_calibration.hpp's CalibrationRemote over the client library).

#include <memory>

#include "cmd_calibration.hpp"
#include "dds_backend.hpp"

namespace contimo::cli {

//! Throws std::runtime_error if the DDS entities cannot be created.
std::unique_ptr<CalibrationRemote> make_dds_calibration(const DdsOptions& options);

}  // namespace contimo::cli
