/* The narrow interface between the libidl walker (idl_walk.c, C: libidl's headers do not
 * compile as C++) and the generator (sink.cpp, C++). The walker reports every struct, member and
 * constant of the parsed IDL in declaration order; the sink builds the type model and writes the
 * generated files. Strings passed in are copied. */
#ifndef OVERWATCH_IDLGEN_SINK_H
#define OVERWATCH_IDLGEN_SINK_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ovw_sink ovw_sink_t;

typedef enum ovw_kind {
  OVW_BOOL,
  OVW_OCTET,
  OVW_INT8,
  OVW_UINT8,
  OVW_INT16,
  OVW_UINT16,
  OVW_INT32,
  OVW_UINT32,
  OVW_INT64,
  OVW_UINT64,
  OVW_FLOAT,
  OVW_DOUBLE,
  OVW_STRING,
  OVW_STRUCT
} ovw_kind_t;

typedef enum ovw_shape { OVW_SINGLE, OVW_ARRAY, OVW_SEQUENCE } ovw_shape_t;

/* string_bound: OVW_STRING only, 0 = unbounded. struct_name: OVW_STRUCT only, "pkg::msg::Name". */
typedef struct ovw_type {
  ovw_kind_t kind;
  uint32_t string_bound;
  const char *struct_name;
} ovw_type_t;

ovw_sink_t *ovw_sink_create(void);
void ovw_sink_destroy(ovw_sink_t *sink);

/* scope: "pkg::msg"; file: relative to the IDL root, "pkg/msg/Name.idl". Members follow. */
void ovw_sink_add_struct(ovw_sink_t *sink, const char *scope, const char *name, const char *file,
                         bool topic);
/* size: OVW_ARRAY the element count; OVW_SEQUENCE the bound, 0 = unbounded. */
void ovw_sink_add_member(ovw_sink_t *sink, const char *name, ovw_type_t type, ovw_shape_t shape,
                         uint32_t size);
/* scope: the enclosing modules, "pkg::msg" or "pkg::msg::Name_Constants"; value: a literal
 * without type suffix (167, -5, 0.5, "text" quoted and escaped as in C, true). */
void ovw_sink_add_constant(ovw_sink_t *sink, const char *scope, const char *name, ovw_type_t type,
                           const char *value, const char *file);

/* Writes the parts named in `parts` (comma separated: mirrors, samples, fastdds, cyclone) under
 * out_dir for the vendor-neutral namespace cpp_namespace ("overwatch::msgs"). Prints one line
 * per problem on stderr; returns 0 on success. */
int ovw_sink_generate(ovw_sink_t *sink, const char *out_dir, const char *cpp_namespace,
                      const char *parts);

#ifdef __cplusplus
}
#endif

#endif /* OVERWATCH_IDLGEN_SINK_H */
