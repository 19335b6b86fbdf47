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

static int failed(const char* what, dds_return_t rc) {
  fprintf(stderr, "contimo-cyclone: %s: %s\n", what, dds_strretcode(rc));
  return rc < 0 ? rc : -1;
}

static uint64_t steady_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (uint64_t)t.tv_sec * 1000000000u + (uint64_t)t.tv_nsec;
}

/* Request and reply: reliable and volatile like the daemon's endpoints (idl/wire/qos.cpp). Cyclone's readers are
 * best-effort by default, which a reliable writer matches but which would lose a reply to a dropped datagram. */
static dds_qos_t* request_reply_qos(void) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 64);
  return q;
}

/* Status: transient-local, one sample per daemon instance, so a new reader gets each daemon's last one at once. */
static dds_qos_t* status_qos(void) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  return q;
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

  s->participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (s->participant < 0) return failed("dds_create_participant", s->participant);

  dds_qos_t* rr = request_reply_qos();
  dds_qos_t* st = status_qos();
  char reply_topic[96];
  snprintf(reply_topic, sizeof reply_topic, "%s%s", reply_topic_prefix, s->client_id);
  const dds_entity_t t_request = dds_create_topic(s->participant, &contimo_msgs_Request_desc, request_topic, NULL, NULL);
  const dds_entity_t t_reply = dds_create_topic(s->participant, &contimo_msgs_Reply_desc, reply_topic, NULL, NULL);
  const dds_entity_t t_status =
      dds_create_topic(s->participant, &contimo_msgs_ServiceStatus_desc, status_topic, NULL, NULL);
  int rc = 0;
  if (t_request < 0) rc = failed("create topic contimo_request", t_request);
  else if (t_reply < 0) rc = failed("create the reply topic", t_reply);
  else if (t_status < 0) rc = failed("create topic contimo_status", t_status);
  if (rc == 0) {
    s->request_writer = dds_create_writer(s->participant, t_request, rr, NULL);
    s->reply_reader = dds_create_reader(s->participant, t_reply, rr, NULL);
    s->status_reader = dds_create_reader(s->participant, t_status, st, NULL);
    if (s->request_writer < 0) rc = failed("create the request writer", s->request_writer);
    else if (s->reply_reader < 0) rc = failed("create the reply reader", s->reply_reader);
    else if (s->status_reader < 0) rc = failed("create the status reader", s->status_reader);
  }
  dds_delete_qos(rr);
  dds_delete_qos(st);
  if (rc == 0) {
    s->waitset = dds_create_waitset(s->participant);
    const dds_entity_t cond = dds_create_readcondition(s->reply_reader, DDS_ANY_STATE);
    if (s->waitset < 0 || cond < 0 || dds_waitset_attach(s->waitset, cond, 0) < 0) rc = failed("waitset", -1);
  }
  if (rc != 0) cc_close(s);
  return rc;
}

void cc_close(cc_session* s) {
  if (s->participant > 0) dds_delete(s->participant);
  s->participant = 0;
}

static int matched(const cc_session* s) {
  dds_publication_matched_status_t p;
  dds_subscription_matched_status_t r;
  if (dds_get_publication_matched_status(s->request_writer, &p) < 0) return 0;
  if (dds_get_subscription_matched_status(s->reply_reader, &r) < 0) return 0;
  return p.current_count > 0 && r.current_count > 0;
}

/* Takes replies until one answers (client_id, request_id) or `deadline` passes; others (a late ping's answer) are
 * dropped. */
static int await_reply(cc_session* s, uint64_t request_id, dds_time_t deadline, cc_reply* out) {
  for (;;) {
    void* loan[1] = {NULL};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(s->reply_reader, loan, info, 1, 1);
    if (n < 0) return failed("take a reply", n);
    if (n == 1) {
      const contimo_msgs_Reply* r = loan[0];
      if (info[0].valid_data && r->request_id == request_id && strcmp(r->client_id, s->client_id) == 0) {
        out->loan[0] = loan[0];
        out->reply = r;
        out->reader = s->reply_reader;
        return 0;
      }
      dds_return_loan(s->reply_reader, loan, n);
      continue;
    }
    if (dds_time() >= deadline) return -1;
    const dds_return_t w = dds_waitset_wait_until(s->waitset, NULL, 0, deadline);
    if (w < 0) return failed("wait for a reply", w);
  }
}

static int send_request(cc_session* s, contimo_msgs_Request* request, uint64_t* id) {
  *id = s->next_request_id++;
  request->client_id = s->client_id;
  request->request_id = *id;
  request->sent_ns = steady_ns();
  const dds_return_t rc = dds_write(s->request_writer, request);
  return rc < 0 ? failed("write a request", rc) : 0;
}

int cc_wait_for_service(cc_session* s, dds_time_t deadline) {
  while (!matched(s)) {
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
