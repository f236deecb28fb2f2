#include "cyclone_raw_sertype.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

namespace overwatch::dds::cyclone {

namespace {

// C layouts: the ddsi base first, so Cyclone's pointers are ours.
struct RawType {
  ddsi_sertype base;
};

struct RawData {
  ddsi_serdata base;
  std::vector<std::uint8_t> bytes;  // size() rounded up to 4 with zeros (DDSI may ask for it)
  std::uint32_t size = 0;           // the serialized size
};

// What dds_read/dds_take (not used by overwatch) hand out for this type: a malloc'ed copy.
struct RawSampleCopy {
  void* data;
  std::uint32_t size;
};

RawData* AsData(const ddsi_serdata* d) { return reinterpret_cast<RawData*>(const_cast<ddsi_serdata*>(d)); }

RawData* NewData(const ddsi_sertype* type, ddsi_serdata_kind kind, std::size_t size) {
  auto* d = new RawData;
  ddsi_serdata_init(&d->base, type, kind);
  d->base.hash = type != nullptr ? type->serdata_basehash : 0;  // keyless: one instance
  d->size = static_cast<std::uint32_t>(size);
  d->bytes.assign((size + 3) & ~std::size_t{3}, 0);
  return d;
}

// ---- serdata ops -------------------------------------------------------------------------

bool EqKey(const ddsi_serdata*, const ddsi_serdata*) { return true; }
uint32_t GetSize(const ddsi_serdata* d) { return AsData(d)->size; }
void FreeData(ddsi_serdata* d) { delete AsData(d); }

ddsi_serdata* FromSer(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* frag, size_t size) {
  RawData* d = NewData(type, kind, kind == SDK_DATA ? size : 0);
  if (kind != SDK_DATA) return &d->base;
  // Fragments may overlap; each covers [min, maxp1) of the sample.
  std::uint32_t done = 0;
  for (; frag != nullptr && done < size; frag = frag->nextfrag) {
    if (frag->maxp1 <= done) continue;
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(frag->rmsg, NN_RDATA_PAYLOAD_OFF(frag));
    const std::uint32_t end = std::min<std::uint32_t>(frag->maxp1, static_cast<std::uint32_t>(size));
    std::memcpy(d->bytes.data() + done, payload + (done - frag->min), end - done);
    done = end;
  }
  return &d->base;
}

ddsi_serdata* FromSerIov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                         const ddsrt_iovec_t* iov, size_t size) {
  RawData* d = NewData(type, kind, kind == SDK_DATA ? size : 0);
  if (kind != SDK_DATA) return &d->base;
  std::size_t at = 0;
  for (ddsrt_msg_iovlen_t i = 0; i < niov && at < size; ++i) {
    const std::size_t n = std::min<std::size_t>(iov[i].iov_len, size - at);
    std::memcpy(d->bytes.data() + at, iov[i].iov_base, n);
    at += n;
  }
  return &d->base;
}

ddsi_serdata* FromKeyhash(const ddsi_sertype* type, const ddsi_keyhash*) {
  return &NewData(type, SDK_KEY, 0)->base;
}

// sample: a RawSampleCopy (dds_write on a raw writer: not used by overwatch, kept correct).
ddsi_serdata* FromSample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  const auto* s = static_cast<const RawSampleCopy*>(sample);
  ddsrt_iovec_t iov{};
  iov.iov_base = s->data;
  iov.iov_len = static_cast<ddsrt_iov_len_t>(s->size);
  return FromSerIov(type, kind, 1, &iov, s->size);
}

void ToSer(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, AsData(d)->bytes.data() + off, sz);
}

ddsi_serdata* ToSerRef(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = AsData(d)->bytes.data() + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void ToSerUnref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool ToSample(const ddsi_serdata* d, void* sample, void**, void*) {
  auto* s = static_cast<RawSampleCopy*>(sample);
  const RawData* data = AsData(d);
  std::free(s->data);
  s->data = std::malloc(std::max<std::uint32_t>(data->size, 1));
  if (s->data == nullptr) return false;
  std::memcpy(s->data, data->bytes.data(), data->size);
  s->size = data->size;
  return true;
}

// Keyless: the untyped form (used to key instances) is empty.
ddsi_serdata* ToUntyped(const ddsi_serdata* d) {
  RawData* u = NewData(d->type, SDK_KEY, 0);
  u->base.type = nullptr;
  return &u->base;
}

bool UntypedToSample(const ddsi_sertype*, const ddsi_serdata*, void*, void**, void*) { return true; }

size_t Print(const ddsi_sertype*, const ddsi_serdata* d, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "(%u serialized bytes)", d != nullptr ? AsData(d)->size : 0u));
}

void GetKeyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf, 0, sizeof(*buf)); }

const ddsi_serdata_ops kSerdataOps = [] {
  ddsi_serdata_ops ops{};
  ops.eqkey = EqKey;
  ops.get_size = GetSize;
  ops.from_ser = FromSer;
  ops.from_ser_iov = FromSerIov;
  ops.from_keyhash = FromKeyhash;
  ops.from_sample = FromSample;
  ops.to_ser = ToSer;
  ops.to_ser_ref = ToSerRef;
  ops.to_ser_unref = ToSerUnref;
  ops.to_sample = ToSample;
  ops.to_untyped = ToUntyped;
  ops.untyped_to_sample = UntypedToSample;
  ops.free = FreeData;
  ops.print = Print;
  ops.get_keyhash = GetKeyhash;
  return ops;  // DDS_HAS_SHM ops stay null: overwatch's configs use no iceoryx
}();

// ---- sertype ops -------------------------------------------------------------------------

void FreeType(ddsi_sertype* t) {
  ddsi_sertype_fini(t);
  delete reinterpret_cast<RawType*>(t);
}

void ZeroSamples(const ddsi_sertype*, void* samples, size_t count) {
  std::memset(samples, 0, count * sizeof(RawSampleCopy));
}

void ReallocSamples(void** ptrs, const ddsi_sertype*, void* old, size_t oldcount, size_t count) {
  auto* fresh = static_cast<RawSampleCopy*>(std::realloc(old, std::max<size_t>(count, 1) * sizeof(RawSampleCopy)));
  if (fresh != nullptr && count > oldcount) std::memset(fresh + oldcount, 0, (count - oldcount) * sizeof(RawSampleCopy));
  for (size_t i = 0; i < count; ++i) ptrs[i] = fresh != nullptr ? fresh + i : nullptr;
}

void FreeSamples(const ddsi_sertype*, void** ptrs, size_t count, dds_free_op_t op) {
  if (count == 0 || ptrs[0] == nullptr) return;
  auto* samples = static_cast<RawSampleCopy*>(ptrs[0]);
  if (op & DDS_FREE_CONTENTS_BIT) {
    for (size_t i = 0; i < count; ++i) {
      std::free(samples[i].data);
      samples[i] = RawSampleCopy{nullptr, 0};
    }
  }
  if (op & DDS_FREE_ALL_BIT) std::free(samples);
}

bool EqualTypes(const ddsi_sertype*, const ddsi_sertype*) { return true; }  // same name and ops
uint32_t HashType(const ddsi_sertype*) { return 0; }

size_t SerializedSize(const ddsi_sertype*, const void* sample) {
  return static_cast<const RawSampleCopy*>(sample)->size;
}

bool SerializeInto(const ddsi_sertype*, const void* sample, void* dst, size_t dst_size) {
  const auto* s = static_cast<const RawSampleCopy*>(sample);
  if (dst_size < s->size) return false;
  std::memcpy(dst, s->data, s->size);
  return true;
}

const ddsi_sertype_ops kSertypeOps = [] {
  ddsi_sertype_ops ops{};
  ops.version = ddsi_sertype_v0;
  ops.free = FreeType;
  ops.zero_samples = ZeroSamples;
  ops.realloc_samples = ReallocSamples;
  ops.free_samples = FreeSamples;
  ops.equal = EqualTypes;
  ops.hash = HashType;
  ops.get_serialized_size = SerializedSize;
  ops.serialize_into = SerializeInto;
  return ops;  // no type id, type map or type info: matched by type name, as Fast DDS does here
}();

}  // namespace

ddsi_sertype* NewRawSertype(const std::string& type_name) {
  auto* t = new RawType;
  std::memset(&t->base, 0, sizeof(t->base));
  ddsi_sertype_init_flags(&t->base, type_name.c_str(), &kSertypeOps, &kSerdataOps,
                          DDSI_SERTYPE_FLAG_TOPICKIND_NO_KEY);
  return &t->base;
}

void FreeRawSertype(ddsi_sertype* sertype) { FreeType(sertype); }

ddsi_serdata* RawSerdata(const ddsi_sertype* sertype, const std::uint8_t* data, std::size_t size) {
  ddsrt_iovec_t iov{};  // POSIX struct iovec here: set by name
  iov.iov_base = const_cast<std::uint8_t*>(data);  // only read
  iov.iov_len = static_cast<ddsrt_iov_len_t>(size);
  ddsi_serdata* d = ddsi_serdata_from_ser_iov(sertype, SDK_DATA, 1, &iov, size);
  d->timestamp.v = dds_time();
  return d;
}

std::vector<std::uint8_t> SerializedBytes(const ddsi_serdata* serdata) {
  std::vector<std::uint8_t> out(ddsi_serdata_size(serdata));
  ddsi_serdata_to_ser(serdata, 0, out.size(), out.data());
  return out;
}

void Unref(ddsi_serdata* serdata) { ddsi_serdata_unref(serdata); }

}  // namespace overwatch::dds::cyclone
