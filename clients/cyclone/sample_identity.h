#ifndef CONTIMO_CYCLONE_SAMPLE_IDENTITY_H
#define CONTIMO_CYCLONE_SAMPLE_IDENTITY_H
/* The related sample identity of a received sample: how a ROS 2 service reply names its request under
 * rmw_fastrtps (the replier writes the request's writer GUID and sequence number into the DATA submessage's
 * inline QoS, PID_RELATED_SAMPLE_IDENTITY). Cyclone DDS 0.10 has no API for it: it neither sets nor shows sample
 * identities. So a reader's type gets a deserialisation hook that reads the parameter from the received DATA
 * submessage (through Cyclone 0.10's internal receive buffer headers, dds/ddsi/q_radmin.h) and remembers it for
 * the sample the hook made; the application takes samples with dds_takecdr and asks for the identity of each.
 * A sample from the local participant or without the parameter has none. */

#include <stdbool.h>
#include <stdint.h>

#include "dds/dds.h"
#include "dds/ddsi/ddsi_serdata.h"

typedef struct cc_sample_identity {
  uint8_t writer_guid[16]; /* GUID prefix (12) and entity id (4), as on the wire */
  int64_t sequence_number;
} cc_sample_identity;

/* Hooks the deserialisation of the type `serdata` belongs to (idempotent): samples of that type received from
 * now on have their related sample identity recorded. False when the sample was made before the hook (its
 * identity is unknown). */
bool cc_identity_hook(const struct ddsi_serdata* serdata);

/* The related sample identity of a sample taken with dds_takecdr; false when it had none or came before the
 * hook. */
bool cc_identity_of(const struct ddsi_serdata* serdata, cc_sample_identity* out);

#endif
