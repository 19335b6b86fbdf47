// `contimo ik|fk --model kinetostatic` without --local: the same requests, answered by contimod.
#include "kinetostatic_dds.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "contimo_client/client.hpp"
#include "contimo_cli/dds_errors.hpp"

namespace contimo::cli {
namespace {

using client::Code;

class DdsKinetostatic final : public KinetostaticBackend {
 public:
  explicit DdsKinetostatic(const DdsOptions& o) : client_(client_options(o)) {
    call_.timeout = client::Millis(static_cast<int64_t>(o.timeout_s * 1000.0));
    call_.warm_start = false;  // answers as --local gives them (no daemon-side seed)
  }

  RobotDescription describe(const std::string& robot) override {
    client::Result r = client_.describe(robot, call_);
    if (r.code == Code::invalid_request) throw std::runtime_error(strip_op(r.message, "describe"));
    if (!r.ok()) throw service_failure(r);
    return client::description_of(r);
  }
  KinetostaticTimed ik(const RobotDescription& d, const KinetostaticIkRequest& q) override {
    return timed("ik", client_.kinetostatic_ik(d.name, q, call_));
  }
  KinetostaticTimed fk(const RobotDescription& d, const KinetostaticFkRequest& q) override {
    return timed("fk", client_.kinetostatic_fk(d.name, q, call_));
  }

 private:
  //! Service statuses are errors (exit 3), as in the constant-curvature DDS backend; solver statuses are answers.
  static KinetostaticTimed timed(const char* op, const client::Result& r) {
    if (static_cast<int>(r.code) >= 100) throw service_failure(r);
    if (!r.reply && r.code == Code::invalid_request)  // refused before solving (validation): say it as --local would
      throw std::runtime_error(strip_op(r.message, op));
    return {client::kinetostatic_of(r), r.solve_time_us};
  }

  client::Client client_;
  client::CallOptions call_;
};

}  // namespace

std::unique_ptr<KinetostaticBackend> make_dds_kinetostatic_backend(const DdsOptions& options) {
  return std::make_unique<DdsKinetostatic>(options);
}

}  // namespace contimo::cli
