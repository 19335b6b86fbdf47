#ifndef CONTIMO_CYCLONE_ENDPOINTS_H
#define CONTIMO_CYCLONE_ENDPOINTS_H
/* What both naming modes of the client open (session.h: the daemon's own names; ros2_session.h: its ROS 2 names):
 * one participant, a request writer, a reply reader with a waitset on it, and a status reader. */

#include <stdint.h>

#include "dds/dds.h"

typedef struct cc_endpoints {
  dds_entity_t participant;
  dds_entity_t request_writer;
  dds_entity_t reply_reader;
  dds_entity_t status_reader;
  dds_entity_t waitset; /* a read condition on the reply reader */
} cc_endpoints;

/* One topic: its DDS name and the type idlc generated. */
typedef struct cc_topic {
  const char* name;
  const dds_topic_descriptor_t* type;
} cc_topic;

/* Prints "contimo-cyclone: WHAT: <reason>" and returns rc (-1 when rc is not negative). */
int cc_failed(const char* what, dds_return_t rc);

/* Requests and replies: reliable and volatile like the daemon's endpoints (idl/wire/qos.cpp), a history of
 * `depth`. Cyclone's readers are best-effort by default, which a reliable writer matches but which would lose a
 * reply to a dropped datagram. Delete with dds_delete_qos. */
dds_qos_t* cc_request_reply_qos(int32_t depth);
/* Status: transient-local, depth 1, so a new reader gets the last sample at once. */
dds_qos_t* cc_status_qos(void);

/* Creates everything on `domain` (the request and reply endpoints with `request_reply_qos`); `before_endpoints`,
 * if given, runs after the topics exist and before any writer or reader does. 0, or a negative DDS return code
 * (the reason is printed and whatever was made is deleted). */
int cc_endpoints_open(cc_endpoints* e, uint32_t domain, cc_topic request, cc_topic reply, cc_topic status,
                      const dds_qos_t* request_reply_qos, void (*before_endpoints)(dds_entity_t participant));
void cc_endpoints_close(cc_endpoints* e);

/* Whether the request writer and the reply reader each match at least one endpoint of the daemon. */
int cc_endpoints_matched(const cc_endpoints* e);

#endif
