#pragma once
// A Cyclone DDS sertype whose serdata is the serialized sample itself (encapsulation header
// included), for raw writers and readers of any keyless type, by type name alone.
//
// Stability: Cyclone 0.10 has no public API for this. It uses the sertype/serdata interface of
// dds/ddsi/ddsi_sertype.h and ddsi_serdata.h, and the fragment chain of dds/ddsi/q_radmin.h,
// which Debian's cyclonedds-dev installs but which are internal: 0.11 renames q_radmin.h to
// ddsi_radmin.h (nn_rdata -> ddsi_rdata) and changes the ops tables. rmw_cyclonedds does the
// same, for the same reason. Everything that touches them is in cyclone_raw_sertype.cpp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <dds/dds.h>

struct ddsi_sertype;
struct ddsi_serdata;

namespace overwatch::dds::cyclone {

// A new sertype for type_name (keyless). Owned by the caller until dds_create_topic_sertype
// succeeds with it; FreeRawSertype otherwise.
ddsi_sertype* NewRawSertype(const std::string& type_name);
void FreeRawSertype(ddsi_sertype* sertype);

// A serdata (one reference) holding a copy of [data, data + size), for dds_writecdr.
ddsi_serdata* RawSerdata(const ddsi_sertype* sertype, const std::uint8_t* data, std::size_t size);

// The serialized bytes of any serdata (ours or another sertype's), header included.
std::vector<std::uint8_t> SerializedBytes(const ddsi_serdata* serdata);
void Unref(ddsi_serdata* serdata);

}  // namespace overwatch::dds::cyclone
