#pragma once
//! The client library's one header with the generated IDL types (contimo_msgs): for tests and tools that send a
//! request exactly as they built it, or read a reply field no decoder of client.hpp covers. Applications use
//! client.hpp alone.

#include <future>

#include "contimo.h"
#include "contimo_client/client.hpp"

namespace contimo::client {

//! What Result::reply points to: the reply as it came off the wire.
struct RawReply {
  contimo_msgs::Reply msg;
};

namespace raw {

//! Sends `request` as it is; client_id, request_id, sent_ns, warm_start, model and deadline_ns are set here from
//! the client and `o`, as for every typed call.
std::future<Result> send_async(Client& client, contimo_msgs::Request request, const CallOptions& o = {});

//! The reply a Result carries (null when it carried no feature section; see Result::reply).
inline const contimo_msgs::Reply* reply_of(const Result& r) { return r.reply ? &r.reply->msg : nullptr; }

//! IDL -> client types, as the client converts what it receives.
ServiceStatus to_service_status(const contimo_msgs::ServiceStatus& s);
JobInfo to_job_info(const contimo_msgs::JobReply& j);

}  // namespace raw
}  // namespace contimo::client
