#include "contimo_idl/cdr_prescan.hpp"

#include <cstring>

// The schema below is idl/contimo.idl, field for field, in its order; a change there must be made here too
// (tests/service/test_guarded_types.cpp walks a sample with every sequence filled and requires the scan to end
// exactly where the generated serializer ended, so a forgotten field fails it).
//
// Fast CDR 1.0.26 as fastddsgen 2.x code reads it: the body starts after the 4-byte encapsulation and alignment
// is relative to that start; a primitive of size 1, 2, 4 or 8 is aligned to its size (doubles and 64-bit integers
// to 8); a boolean and an octet are 1 byte, an enum and a long 4; an array of primitives is aligned once and
// packed; a string is a 4-byte length (terminating NUL included) and that many bytes; a sequence is a 4-byte
// count and its elements, the first aligned only if the count is not 0; a struct has no padding of its own.

namespace contimo::idl::prescan {
namespace {

struct Refused {};  // thrown inside the walk only, caught by scan()

constexpr std::size_t kBoolean = 1, kOctet = 1, kLong = 4, kEnum = 4, kULongLong = 8, kDouble = 8;

class Walker;
using Schema = void (*)(Walker&);

class Walker {
 public:
  //! Walks a CDR body of `size` bytes; `swap`: its byte order is not this host's.
  Walker(const std::uint8_t* body, std::size_t size, bool swap) : body_(body), size_(size), swap_(swap) {}

  //! `count` primitives of `size` bytes: a field, or a fixed array of them.
  void primitive(std::size_t size, std::size_t count = 1) {
    if (measuring()) {
      pos_ += size * count;
      return;
    }
    align(size);
    take(size * count);
  }
  void string() {
    const std::uint32_t n = length_field();
    if (!measuring()) take(n);
  }
  //! A fixed array of structs.
  void array(std::size_t count, Schema element) {
    for (std::size_t i = 0; i < count; ++i) element(*this);
  }
  //! sequence<struct or string>: the claimed count must fit at the element's smallest wire size, then each element
  //! is walked (its own strings and sequences are checked as they come).
  void sequence(Schema element) {
    const std::uint32_t n = length_field();
    if (measuring() || n == 0) return;
    fits(n, smallest(element));
    for (std::uint32_t i = 0; i < n; ++i) element(*this);
  }
  //! sequence<primitive>: checked and skipped at once (a workspace grid holds millions of octets).
  void primitive_sequence(std::size_t size) {
    const std::uint32_t n = length_field();
    if (measuring() || n == 0) return;
    fits(n, size);
    primitive(size, n);
  }

  std::size_t position() const { return pos_; }

  //! The smallest number of bytes `element` can take on the wire: its primitives without padding, its strings
  //! and sequences empty. A lower bound for any alignment it may start at, so checking with it never refuses a
  //! sample Fast CDR could decode.
  static std::size_t smallest(Schema element) {
    Walker m(nullptr, 0, false);
    element(m);
    return m.pos_;
  }

 private:
  bool measuring() const { return body_ == nullptr; }

  void align(std::size_t size) {
    const std::size_t a = size < 8 ? size : 8;
    pos_ = (pos_ + a - 1) / a * a;  // pos_ <= size_ (48 MiB at most): no overflow
  }
  void take(std::size_t n) {
    if (pos_ > size_ || n > size_ - pos_) throw Refused{};
    pos_ += n;
  }
  //! Before any element is allocated: `n` elements of at least `min_bytes` each in what remains.
  void fits(std::uint32_t n, std::size_t min_bytes) const {
    if (static_cast<std::uint64_t>(n) * min_bytes > size_ - pos_) throw Refused{};
  }
  //! A string's or sequence's 4-byte length.
  std::uint32_t length_field() {
    if (measuring()) {
      pos_ += 4;
      return 0;
    }
    align(4);
    take(4);
    std::uint32_t v = 0;
    std::memcpy(&v, body_ + pos_ - 4, 4);
    return swap_ ? __builtin_bswap32(v) : v;
  }

  const std::uint8_t* body_;  // nullptr: measuring
  std::size_t size_;
  bool swap_;
  std::size_t pos_ = 0;
};

// --- idl/contimo.idl ---------------------------------------------------------------------------------------------

void double_element(Walker& w) { w.primitive(kDouble); }

void load_spec(Walker& w) {
  w.primitive(kBoolean);             // gravity_off
  w.primitive_sequence(kDouble);     // gravity_direction
  w.primitive(kDouble, 3);           // force[3]
  w.primitive(kDouble, 3);           // moment[3]
  w.primitive(kBoolean);             // sample_shapes
}

void constrained_spec(Walker& w) {
  w.primitive(kLong);                // policy
  w.primitive(kDouble);              // min_singularity
  w.primitive(kBoolean);             // interference_off
  w.string();                        // fault
}

void job_goal(Walker& w) {
  w.primitive(kLong);                // kind
  w.primitive(kDouble);              // resolution
  w.primitive(kDouble);              // phi
  w.primitive(kBoolean);             // interference_off
}

void request_fields(Walker& w) {
  w.string();                        // client_id
  w.primitive(kULongLong);           // request_id
  w.primitive(kEnum);                // op
  w.string();                        // robot
  w.primitive(kEnum);                // model
  w.primitive(kLong);                // input_kind
  w.primitive_sequence(kDouble);     // input
  w.primitive_sequence(kDouble);     // seed
  w.primitive(kBoolean);             // warm_start
  w.primitive(kULongLong);           // deadline_ns
  w.primitive(kULongLong);           // sent_ns
  w.sequence(load_spec);             // load
  w.sequence(constrained_spec);      // constrained
  w.string();                        // motion_spec
  w.sequence(job_goal);              // job
  w.primitive(kULongLong);           // job_id
}

void trajectory_sample(Walker& w) {
  w.primitive(kDouble);              // t
  w.primitive(kLong);                // segment
  w.primitive(kDouble);              // s
  w.primitive(kDouble);              // v
  w.primitive(kDouble);              // a
  w.primitive(kDouble, 3);           // pose[3]
  w.primitive(kDouble, 3);           // actuation[3]
  w.primitive(kDouble, 3);           // actuation_velocity[3]
  w.primitive(kDouble, 3);           // bending_angle[3]
  w.primitive(kDouble);              // singularity
  w.primitive(kLong);                // det_a_sign
  w.primitive(kLong);                // det_b_sign
}

void plan_result(Walker& w) {
  w.primitive(kDouble);              // duration
  w.primitive(kDouble);              // length
  w.primitive(kLong);                // check
  w.primitive(kLong);                // failed_sample
  w.primitive(kDouble);              // failed_time
  w.primitive(kDouble, 3);           // failed_pose[3]
  w.sequence(trajectory_sample);     // samples
}

void translator(Walker& w) {
  w.primitive(kDouble, 3);           // tip_force[3]
  w.primitive(kDouble, 3);           // tip_moment[3]
  w.primitive(kDouble, 3);           // base_force[3]
  w.primitive(kDouble, 3);           // base_moment[3]
  w.primitive(kDouble);              // pj_bending
  w.primitive(kDouble);              // dj_bending
  w.primitive_sequence(kDouble);     // shape
}

void kinetostatic_result(Walker& w) {
  w.primitive(kDouble, 9);           // compliance[9]
  w.array(3, translator);            // translators[3]
  w.primitive(kDouble, 3);           // constraint_moment[3]
  w.primitive(kDouble);              // residual_position
  w.primitive(kDouble);              // residual_tangent
  w.primitive(kDouble);              // residual_force
  w.primitive(kLong);                // load_steps
  w.primitive(kDouble, 9);           // inverse_jacobian[9]
}

void active_constraint(Walker& w) {
  w.string();                        // name
  w.primitive(kDouble);              // value
  w.primitive(kDouble);              // bound
}

void constrained_result(Walker& w) {
  w.primitive(kDouble);              // distance
  w.primitive(kDouble);              // max_violation
  w.sequence(active_constraint);     // active
  w.primitive(kBoolean);             // used_ipopt
  w.string();                        // ipopt_status
  w.primitive(kLong);                // ipopt_iterations
}

void workspace_result(Walker& w) {
  w.primitive(kLong);                // robot_type
  w.primitive(kDouble);              // resolution
  w.primitive(kDouble);              // phi
  w.primitive(kBoolean);             // interference
  w.primitive(kDouble, 3);           // origin[3]
  w.primitive(kLong, 3);             // cells[3]
  w.primitive_sequence(kOctet);      // inside_bits
  w.primitive(kULongLong);           // count
  w.primitive(kDouble);              // measure
  w.primitive(kULongLong);           // rejected_by_interference
  w.primitive(kDouble);              // elapsed_s
}

void job_reply(Walker& w) {
  w.primitive(kULongLong);           // job_id
  w.primitive(kLong);                // kind
  w.primitive(kLong);                // state
  w.primitive(kDouble);              // progress
  w.primitive(kDouble);              // elapsed_s
  w.sequence(workspace_result);      // workspace
}

void reply_fields(Walker& w) {
  w.string();                        // client_id
  w.primitive(kULongLong);           // request_id
  w.primitive(kEnum);                // op
  w.primitive(kLong);                // status
  w.string();                        // message
  w.primitive(kLong);                // robot_type
  w.primitive(kDouble, 3);           // pose[3]
  w.primitive(kDouble, 3);           // actuation[3]
  w.primitive(kDouble, 3);           // bending_angle[3]
  w.primitive(kDouble, 3);           // bending_plane[3]
  w.primitive(kDouble, 3);           // curvature[3]
  w.primitive(kDouble, 6);           // passive_angles[6]
  w.primitive(kDouble, 9);           // jacobian[9]
  w.primitive(kDouble, 9);           // a[9]
  w.primitive(kDouble, 9);           // b[9]
  w.primitive(kDouble);              // inverse_condition_a
  w.primitive(kDouble);              // min_b
  w.primitive(kLong);                // det_a_sign
  w.primitive(kLong);                // det_b_sign
  w.primitive(kBoolean);             // near_singular
  w.primitive(kLong, 3);             // roots_per_chain[3]
  w.primitive(kLong);                // iterations
  w.primitive(kDouble);              // residual
  w.primitive(kLong);                // limit_kind
  w.primitive(kLong);                // limit_chain
  w.primitive(kDouble);              // limit_value
  w.primitive(kDouble);              // limit_lower
  w.primitive(kDouble);              // limit_upper
  w.primitive(kLong);                // seed_source
  w.primitive(kDouble);              // solve_time_us
  w.string();                        // description
  w.primitive(kULongLong);           // sent_ns
  w.primitive(kLong);                // model
  w.sequence(kinetostatic_result);   // kinetostatic
  w.sequence(constrained_result);    // constrained
  w.sequence(plan_result);           // plan
  w.sequence(job_reply);             // job
}

void op_count(Walker& w) {
  w.string();                        // op
  w.primitive(kLong);                // status
  w.primitive(kULongLong);           // count
}

void op_latency(Walker& w) {
  w.string();                        // op
  w.primitive(kULongLong);           // samples
  w.primitive(kDouble);              // p50_us
  w.primitive(kDouble);              // p90_us
  w.primitive(kDouble);              // p99_us
  w.primitive(kDouble);              // max_us
}

void string_element(Walker& w) { w.string(); }

void service_status(Walker& w) {
  w.string();                        // instance_id (@key)
  w.string();                        // version
  w.primitive(kDouble);              // uptime_s
  w.sequence(string_element);        // robots
  w.primitive(kLong);                // workers
  w.primitive(kLong);                // queue_capacity
  w.primitive(kLong);                // queue_depth
  w.primitive(kLong);                // in_flight
  w.primitive(kULongLong);           // received
  w.sequence(op_count);              // counts
  w.sequence(op_latency);            // latency
  w.primitive(kBoolean);             // shutting_down
  w.primitive(kLong);                // ipopt_workers
  w.primitive(kULongLong);           // ipopt_restarts
  w.primitive(kLong);                // jobs_running
  w.primitive(kLong);                // jobs_kept
  w.primitive(kULongLong);           // warm_cache
  w.primitive(kLong);                // clients
  w.primitive(kULongLong);           // unroutable
  w.primitive(kULongLong);           // refused_clients
  w.primitive(kULongLong);           // evicted_clients
  w.primitive(kULongLong);           // spoofed
  w.primitive(kULongLong);           // withheld
  w.primitive(kULongLong);           // malformed
  w.primitive(kULongLong);           // oversized
  w.primitive(kULongLong);           // jobs_orphaned
}

// --- idl/ros2/contimo_ros2.idl (the one type contimod reads in its ROS 2 naming mode) ----------------------------

void ros2_ik_request_fields(Walker& w) {
  w.string();                        // robot
  w.primitive(kDouble, 3);           // target[3]
  w.primitive_sequence(kDouble);     // seed
  w.primitive(kBoolean);             // warm_start
  w.primitive(kULongLong);           // deadline_ns
}

// The encapsulation as Fast CDR's read_encapsulation() accepts it in DDS_CDR mode: a zero byte, a kind whose only
// bits are little-endian (0x01) and parameter list (0x02; ignored for these final types), two option bytes.
std::optional<std::size_t> scan(const std::uint8_t* data, std::size_t length, Schema schema) {
  if (data == nullptr || length < 4 || data[0] != 0 || (data[1] & ~0x03) != 0) return std::nullopt;
  const bool little = (data[1] & 0x01) != 0;
  const bool host_little = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
  Walker w(data + 4, length - 4, little != host_little);
  try {
    schema(w);
  } catch (const Refused&) {
    return std::nullopt;
  }
  return w.position();
}

}  // namespace

std::optional<std::size_t> request(const std::uint8_t* data, std::size_t length) {
  return scan(data, length, request_fields);
}
std::optional<std::size_t> reply(const std::uint8_t* data, std::size_t length) {
  return scan(data, length, reply_fields);
}
std::optional<std::size_t> status(const std::uint8_t* data, std::size_t length) {
  return scan(data, length, service_status);
}

std::optional<std::size_t> ros2_ik_request(const std::uint8_t* data, std::size_t length) {
  return scan(data, length, ros2_ik_request_fields);
}

}  // namespace contimo::idl::prescan
