#include "endpoints.h"

#include <stdio.h>
#include <string.h>

int cc_failed(const char* what, dds_return_t rc) {
  fprintf(stderr, "contimo-cyclone: %s: %s\n", what, dds_strretcode(rc));
  return rc < 0 ? rc : -1;
}

dds_qos_t* cc_request_reply_qos(int32_t depth) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}

dds_qos_t* cc_status_qos(void) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

static dds_entity_t topic(dds_entity_t participant, cc_topic t, int* rc) {
  const dds_entity_t e = dds_create_topic(participant, t.type, t.name, NULL, NULL);
  if (e < 0 && *rc == 0) {
    char what[160];
    snprintf(what, sizeof what, "create topic %s", t.name);
    *rc = cc_failed(what, e);
  }
  return e;
}

int cc_endpoints_open(cc_endpoints* e, uint32_t domain, cc_topic request, cc_topic reply, cc_topic status,
                      const dds_qos_t* request_reply_qos, void (*before_endpoints)(dds_entity_t participant)) {
  memset(e, 0, sizeof *e);
  e->participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (e->participant < 0) return cc_failed("dds_create_participant", e->participant);
  int rc = 0;
  const dds_entity_t t_request = topic(e->participant, request, &rc);
  const dds_entity_t t_reply = topic(e->participant, reply, &rc);
  const dds_entity_t t_status = topic(e->participant, status, &rc);
  if (rc == 0 && before_endpoints) before_endpoints(e->participant);
  dds_qos_t* st = cc_status_qos();
  if (rc == 0) {
    e->request_writer = dds_create_writer(e->participant, t_request, request_reply_qos, NULL);
    e->reply_reader = dds_create_reader(e->participant, t_reply, request_reply_qos, NULL);
    e->status_reader = dds_create_reader(e->participant, t_status, st, NULL);
    if (e->request_writer < 0) rc = cc_failed("create the request writer", e->request_writer);
    else if (e->reply_reader < 0) rc = cc_failed("create the reply reader", e->reply_reader);
    else if (e->status_reader < 0) rc = cc_failed("create the status reader", e->status_reader);
  }
  dds_delete_qos(st);
  if (rc == 0) {
    e->waitset = dds_create_waitset(e->participant);
    const dds_entity_t cond = dds_create_readcondition(e->reply_reader, DDS_ANY_STATE);
    if (e->waitset < 0 || cond < 0 || dds_waitset_attach(e->waitset, cond, 0) < 0) rc = cc_failed("waitset", -1);
  }
  if (rc != 0) cc_endpoints_close(e);
  return rc;
}

void cc_endpoints_close(cc_endpoints* e) {
  if (e->participant > 0) dds_delete(e->participant);
  e->participant = 0;
}

int cc_endpoints_matched(const cc_endpoints* e) {
  dds_publication_matched_status_t p;
  dds_subscription_matched_status_t r;
  if (dds_get_publication_matched_status(e->request_writer, &p) < 0) return 0;
  if (dds_get_subscription_matched_status(e->reply_reader, &r) < 0) return 0;
  return p.current_count > 0 && r.current_count > 0;
}
