#include "sample_identity.h"

#include <pthread.h>
#include <string.h>

#include "dds/ddsi/q_radmin.h"

/* RTPS 2.3, 9.6.3 (and Fast DDS's own id, which it sends as well). */
enum { PID_SENTINEL_ = 0x0001, PID_RELATED_SAMPLE_IDENTITY_ = 0x0083, PID_FASTDDS_RELATED_SAMPLE_IDENTITY = 0x800f };
enum { SUBMSG_DATA = 0x15, SUBMSG_DATA_FRAG = 0x16, FLAG_LITTLE_ENDIAN = 0x01, FLAG_INLINE_QOS = 0x02 };

/* The samples the hook made recently and their identities. A sample is taken soon after it was made; a slot is
 * reused after `slots` more samples, and a pointer Cyclone reuses for a new sample gets that sample's entry. */
enum { slots = 256 };
static struct {
  const struct ddsi_serdata* sample;
  bool has_identity;
  cc_sample_identity identity;
} recent[slots];
static unsigned next_slot;
static pthread_mutex_t recent_lock = PTHREAD_MUTEX_INITIALIZER;

/* One hooked copy of the serdata operations; Cyclone uses one set for every default-generated type here. */
static const struct ddsi_serdata_ops* original_ops;
static struct ddsi_serdata_ops hooked_ops;

static uint16_t u16(const unsigned char* p, bool little) {
  return little ? (uint16_t)(p[0] | p[1] << 8) : (uint16_t)(p[0] << 8 | p[1]);
}
static uint32_t u32(const unsigned char* p, bool little) {
  return little ? (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24
                : (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

/* The DATA (or DATA_FRAG) submessage of the first fragment: header (id, flags, length), extra flags,
 * octetsToInlineQos, reader id, writer id, writer sequence number, then the inline QoS when flagged. */
static bool related_identity(const struct nn_rdata* fragchain, cc_sample_identity* out) {
  if (!fragchain || fragchain->submsg_zoff == 0) return false;
  const unsigned char* sm = NN_RMSG_PAYLOADOFF(fragchain->rmsg, NN_RDATA_SUBMSG_OFF(fragchain));
  const unsigned char* payload = NN_RMSG_PAYLOADOFF(fragchain->rmsg, NN_RDATA_PAYLOAD_OFF(fragchain));
  if ((sm[0] != SUBMSG_DATA && sm[0] != SUBMSG_DATA_FRAG) || !(sm[1] & FLAG_INLINE_QOS)) return false;
  const bool little = (sm[1] & FLAG_LITTLE_ENDIAN) != 0;
  const unsigned char* p = sm + 8 + u16(sm + 6, little); /* after octetsToInlineQos */
  while (p + 4 <= payload) {
    const uint16_t pid = u16(p, little), len = u16(p + 2, little);
    if (pid == PID_SENTINEL_) return false;
    const unsigned char* value = p + 4;
    if (value + len > payload) return false;
    if ((pid == PID_RELATED_SAMPLE_IDENTITY_ || pid == PID_FASTDDS_RELATED_SAMPLE_IDENTITY) && len >= 24) {
      memcpy(out->writer_guid, value, 16);
      out->sequence_number = (int64_t)((uint64_t)u32(value + 16, little) << 32 | u32(value + 20, little));
      return true;
    }
    p = value + len;
  }
  return false;
}

static struct ddsi_serdata* hooked_from_ser(const struct ddsi_sertype* type, enum ddsi_serdata_kind kind,
                                            const struct nn_rdata* fragchain, size_t size) {
  struct ddsi_serdata* d = original_ops->from_ser(type, kind, fragchain, size);
  if (!d) return d;
  cc_sample_identity id;
  const bool has = related_identity(fragchain, &id);
  pthread_mutex_lock(&recent_lock);
  const unsigned i = next_slot++ % slots;
  recent[i].sample = d;
  recent[i].has_identity = has;
  if (has) recent[i].identity = id;
  pthread_mutex_unlock(&recent_lock);
  return d;
}

bool cc_identity_hook(const struct ddsi_serdata* serdata) {
  struct ddsi_sertype* type = (struct ddsi_sertype*)serdata->type; /* Cyclone's, allocated: writable */
  if (type->serdata_ops == &hooked_ops) return true;
  pthread_mutex_lock(&recent_lock);
  if (!original_ops) {
    original_ops = type->serdata_ops;
    hooked_ops = *original_ops;
    hooked_ops.from_ser = hooked_from_ser;
  }
  const bool same = type->serdata_ops == original_ops;
  if (same) type->serdata_ops = &hooked_ops;
  pthread_mutex_unlock(&recent_lock);
  return false;
}

bool cc_identity_of(const struct ddsi_serdata* serdata, cc_sample_identity* out) {
  bool found = false;
  pthread_mutex_lock(&recent_lock);
  for (unsigned k = 1; k <= slots && k <= next_slot; ++k) { /* newest first: a reused pointer's latest entry */
    const unsigned i = (next_slot - k) % slots;
    if (recent[i].sample != serdata) continue;
    found = recent[i].has_identity;
    if (found) *out = recent[i].identity;
    break;
  }
  pthread_mutex_unlock(&recent_lock);
  return found;
}
