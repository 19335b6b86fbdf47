#include "session.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* The daemon's topics and type names (idl/wire/include/contimo_wire/qos.hpp); the type names are the IDL's
 * scoped names, which idlc and fastddsgen both write as "contimo_msgs::Request" and so on. */
static const char* const request_topic = "contimo_request";
static const char* const reply_topic_prefix = "contimo_reply/";
static const char* const status_topic = "contimo_status";

static uint64_t steady_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (uint64_t)t.tv_sec * 1000000000u + (uint64_t)t.tv_nsec;
}

void cc_request_init(contimo_msgs_Request* r, contimo_msgs_Operation op, const char* robot) {
  memset(r, 0, sizeof *r);
  r->client_id = (char*)"";
  r->op = op;
  r->robot = (char*)(robot ? robot : "");
  r->model = contimo_msgs_MODEL_CONSTANT_CURVATURE;
  r->motion_spec = (char*)"";
}

int cc_open(cc_session* s, uint32_t domain) {
  memset(s, 0, sizeof *s);
  /* A client id names the reply topic, unique per process: contimo allows [A-Za-z0-9._-] (wire::valid_client_id),
   * Cyclone DDS only [A-Za-z0-9_/] in a topic name. */
  snprintf(s->client_id, sizeof s->client_id, "cyclone_%ld_%llx", (long)getpid(),
           (unsigned long long)(steady_ns() & 0xffffffu));
  s->next_request_id = 1;
  char reply_topic[96];
  snprintf(reply_topic, sizeof reply_topic, "%s%s", reply_topic_prefix, s->client_id);
  dds_qos_t* q = cc_request_reply_qos(64);
  const int rc = cc_endpoints_open(&s->e, domain, (cc_topic){request_topic, &contimo_msgs_Request_desc},
                                   (cc_topic){reply_topic, &contimo_msgs_Reply_desc},
                                   (cc_topic){status_topic, &contimo_msgs_ServiceStatus_desc}, q, NULL);
  dds_delete_qos(q);
  return rc;
}

void cc_close(cc_session* s) { cc_endpoints_close(&s->e); }

/* Takes replies until one answers (client_id, request_id) or `deadline` passes; others (a late ping's answer) are
 * dropped. */
static int await_reply(cc_session* s, uint64_t request_id, dds_time_t deadline, cc_reply* out) {
  for (;;) {
    void* loan[1] = {NULL};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(s->e.reply_reader, loan, info, 1, 1);
    if (n < 0) return cc_failed("take a reply", n);
    if (n == 1) {
      const contimo_msgs_Reply* r = loan[0];
      if (info[0].valid_data && r->request_id == request_id && strcmp(r->client_id, s->client_id) == 0) {
        out->loan[0] = loan[0];
        out->reply = r;
        out->reader = s->e.reply_reader;
        return 0;
      }
      dds_return_loan(s->e.reply_reader, loan, n);
      continue;
    }
    if (dds_time() >= deadline) return -1;
    const dds_return_t w = dds_waitset_wait_until(s->e.waitset, NULL, 0, deadline);
    if (w < 0) return cc_failed("wait for a reply", w);
  }
}

static int send_request(cc_session* s, contimo_msgs_Request* request, uint64_t* id) {
  *id = s->next_request_id++;
  request->client_id = s->client_id;
  request->request_id = *id;
  request->sent_ns = steady_ns();
  const dds_return_t rc = dds_write(s->e.request_writer, request);
  return rc < 0 ? cc_failed("write a request", rc) : 0;
}

int cc_wait_for_service(cc_session* s, dds_time_t deadline) {
  while (!cc_endpoints_matched(&s->e)) {
    if (dds_time() >= deadline) return -1;
    dds_sleepfor(DDS_MSECS(5));
  }
  contimo_msgs_Request ping;
  cc_request_init(&ping, contimo_msgs_OP_PING, "");
  for (;;) {
    uint64_t id;
    if (send_request(s, &ping, &id) != 0) return -1;
    dds_time_t until = dds_time() + DDS_MSECS(100);
    if (until > deadline) until = deadline;
    cc_reply r;
    if (await_reply(s, id, until, &r) == 0) {
      cc_reply_release(&r);
      return 0;
    }
    if (dds_time() >= deadline) return -1;
  }
}

int cc_call(cc_session* s, contimo_msgs_Request* request, dds_time_t deadline, cc_reply* out) {
  uint64_t id;
  if (send_request(s, request, &id) != 0) return -1;
  return await_reply(s, id, deadline, out);
}

void cc_reply_release(cc_reply* r) {
  if (r->loan[0]) dds_return_loan(r->reader, r->loan, 1);
  r->loan[0] = NULL;
  r->reply = NULL;
}
