#pragma once
// What the generated Cyclone glue (cyclone_glue.hpp, written by overwatch_idlgen from the IDL)
// builds on: the Binding<T> it specializes and the helpers its conversions call
// (cyclone_wire.hpp).
//
// For every IDL struct the glue defines, in namespace overwatch::dds::cyclone,
//   void ToWire(const msgs::T& in, <idlc C struct>& out, wire::Scratch& scratch);
//       fills out so that it BORROWS from in and scratch (no copy of strings or sequence data;
//       _release false): valid for exactly one dds_write while both live unchanged. Throws
//       InvalidSampleError for a string or sequence over its IDL bound.
//   void FromWire(const <idlc C struct>& in, msgs::T& out);   copies out of a (loaned) sample
// and Binding<msgs::T> { Wire; Descriptor() (@topic structs); static ToWire; static FromWire }.
#include <dds/dds.h>

#include "cyclone_wire.hpp"

namespace overwatch::dds::cyclone {

// Binding<T>: the idlc C struct (Wire) and topic descriptor that carry the vendor-neutral
// struct T, and the conversions. Specialized by the generated glue only.
template <class T>
struct Binding;

}  // namespace overwatch::dds::cyclone
