#include "ros2_session.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "dds/ddsi/ddsi_serdata.h"
#include "sample_identity.h"

/* idl/wire/include/contimo_wire/ros2_wire.hpp: ROS 2's DDS names of /contimo/status and /contimo/ik. */
static const char* const status_topic = "rt/contimo/status";
static const char* const request_topic = "rq/contimo/ikRequest";
static const char* const reply_topic = "rr/contimo/ikReply";

/* Puts the identity hook on the reply type before the first reply arrives: a sample of that type written and read
 * locally, on a topic and in a partition of this process's own (no peer matches it or sees the sample), shows the
 * type Cyclone uses for every topic of that type in the domain. Without it, the first reply of the process would be
 * taken before the hook (take_ours drops it, the resend is answered). */
static void hook_reply_type(dds_entity_t participant) {
  char partition[64];
  snprintf(partition, sizeof partition, "contimo_cyclone_probe_%ld", (long)getpid());
  const dds_entity_t topic =
      dds_create_topic(participant, &contimo_srv_dds__Ik_Response__desc, "contimo_cyclone_probe", NULL, NULL);
  if (topic < 0) return;
  const char* partitions[] = {partition};
  dds_qos_t* q = cc_request_reply_qos(1);
  dds_qset_partition(q, 1, partitions);
  const dds_entity_t pub = dds_create_publisher(participant, q, NULL);
  const dds_entity_t sub = dds_create_subscriber(participant, q, NULL);
  const dds_entity_t w = pub < 0 ? pub : dds_create_writer(pub, topic, q, NULL);
  const dds_entity_t r = sub < 0 ? sub : dds_create_reader(sub, topic, q, NULL);
  dds_delete_qos(q);
  contimo_srv_dds__Ik_Response_ probe;
  memset(&probe, 0, sizeof probe);
  probe.message = (char*)"";
  struct ddsi_serdata* d = NULL;
  dds_sample_info_t info;
  if (w > 0 && r > 0 && dds_write(w, &probe) == 0 && dds_takecdr(r, &d, 1, &info, 0) == 1) {
    cc_identity_hook(d);
    ddsi_serdata_unref(d);
  }
  if (pub > 0) dds_delete(pub);
  if (sub > 0) dds_delete(sub);
  dds_delete(topic);
}

int cc_ros2_open(cc_ros2* s, uint32_t domain) {
  memset(s, 0, sizeof *s);
  /* Reliable and volatile (ROS 2's default service QoS, and the daemon's); deep enough for every caller's replies,
   * which all arrive at this reader. */
  dds_qos_t* q = cc_request_reply_qos(256);
  int rc = cc_endpoints_open(&s->e, domain, (cc_topic){request_topic, &contimo_srv_dds__Ik_Request__desc},
                             (cc_topic){reply_topic, &contimo_srv_dds__Ik_Response__desc},
                             (cc_topic){status_topic, &contimo_msg_dds__ServiceStatus__desc}, q, hook_reply_type);
  dds_delete_qos(q);
  dds_guid_t guid;
  if (rc == 0 && (rc = dds_get_guid(s->e.request_writer, &guid)) < 0) {
    rc = cc_failed("the request writer's GUID", rc);
    cc_ros2_close(s);
  }
  if (rc == 0) memcpy(s->writer_guid, guid.v, sizeof s->writer_guid);
  return rc;
}

void cc_ros2_close(cc_ros2* s) { cc_endpoints_close(&s->e); }

/* Takes replies until one is related to a request of ours numbered first..s->written, or `until` passes.
 * 1: found (out filled), 0: not yet, <0: a DDS error. */
static int take_ours(cc_ros2* s, int64_t first, dds_time_t until, contimo_srv_dds__Ik_Response_* out,
                     int64_t* answered, int* foreign) {
  for (;;) {
    struct ddsi_serdata* d = NULL;
    dds_sample_info_t info;
    const dds_return_t n = dds_takecdr(s->e.reply_reader, &d, 1, &info, 0);
    if (n < 0) return cc_failed("take a reply", n);
    if (n == 1) {
      cc_sample_identity id;
      int ours = 0;
      if (!cc_identity_hook(d)) {
        /* Made before the hook was in place (the first reply of the process): its identity is unknown, so it
         * cannot be claimed; the resend is answered through the hook. */
      } else if (info.valid_data && cc_identity_of(d, &id)) {
        ours = memcmp(id.writer_guid, s->writer_guid, 16) == 0 && id.sequence_number >= first &&
               id.sequence_number <= s->written;
        if (!ours) ++*foreign;
      }
      if (ours) {
        memset(out, 0, sizeof *out);
        const bool ok = ddsi_serdata_to_sample(d, out, NULL, NULL);
        ddsi_serdata_unref(d);
        if (!ok) return cc_failed("decode a reply", -1);
        *answered = id.sequence_number;
        return 1;
      }
      ddsi_serdata_unref(d);
      continue;
    }
    if (dds_time() >= until) return 0;
    const dds_return_t w = dds_waitset_wait_until(s->e.waitset, NULL, 0, until);
    if (w < 0) return cc_failed("wait for a reply", w);
  }
}

int cc_ros2_ik(cc_ros2* s, const contimo_srv_dds__Ik_Request_* request, dds_time_t deadline,
               contimo_srv_dds__Ik_Response_* out, int* sends, int64_t* answered, int* foreign) {
  *sends = 0;
  *foreign = 0;
  while (!cc_endpoints_matched(&s->e)) {
    if (dds_time() >= deadline) return -1;
    dds_sleepfor(DDS_MSECS(5));
  }
  const int64_t first = s->written + 1;
  for (;;) {
    const dds_return_t rc = dds_write(s->e.request_writer, request);
    if (rc < 0) return cc_failed("write a request", rc);
    ++s->written;
    ++*sends;
    dds_time_t until = dds_time() + DDS_MSECS(200);
    if (until > deadline) until = deadline;
    const int r = take_ours(s, first, until, out, answered, foreign);
    if (r != 0) return r > 0 ? 0 : -1;
    if (dds_time() >= deadline) return -1;
  }
}
