/* The idlc generator plugin (`idlc -l <path of this library> -b <IDL root> -o <dir> FILE`): walks
 * the tree libidl parsed and reports every struct, member and constant to the sink (sink.h),
 * which writes the generated C++. What the generated code cannot express (typedefs, enums,
 * unions, @key/@optional members, multi-dimensional arrays, ...) is an error at its IDL line. */
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "idl/processor.h"
#include "idl/tree.h"
#include "idlc/generator.h"
#include "sink.h"

#define NAME_MAX_LENGTH 512
#define SCOPE_DEPTH_MAX 16

static const char *g_namespace = "overwatch::msgs";
static const char *g_parts = "mirrors,samples,fastdds,cyclone";

typedef struct walk {
  const idl_pstate_t *pstate;
  ovw_sink_t *sink;
  char base_dir[NAME_MAX_LENGTH];
} walk_t;

static bool fail(const walk_t *w, const void *node, const char *fmt, ...) {
  char what[NAME_MAX_LENGTH];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  idl_error(w->pstate, idl_location(node), "overwatch_idlgen: %s", what);
  return false;
}

/* The enclosing modules of node as "a::b"; returns how many, or -1 when out does not hold them. */
static int scope_of(const void *node, char *out, size_t size) {
  const char *names[SCOPE_DEPTH_MAX];
  int count = 0;
  for (const void *p = idl_parent(node); p != NULL; p = idl_parent(p)) {
    if (!idl_is_module(p)) continue;
    if (count == SCOPE_DEPTH_MAX) return -1;
    names[count++] = idl_identifier(p);
  }
  size_t used = 0;
  out[0] = '\0';
  for (int i = count - 1; i >= 0; --i) {
    int n = snprintf(out + used, size - used, "%s%s", used > 0 ? "::" : "", names[i]);
    if (n < 0 || (size_t)n >= size - used) return -1;
    used += (size_t)n;
  }
  return count;
}

/* Whether scope is "<pkg>::msg" or below it (the ROS 2 layout every type name relies on). */
static bool in_package_msg(const char *scope, int depth, bool exactly) {
  const char *sep = strstr(scope, "::");
  if (depth < 2 || (exactly && depth != 2) || sep == NULL) return false;
  return strncmp(sep, "::msg", 5) == 0 && (sep[5] == '\0' || sep[5] == ':');
}

static const char *relative_file(const walk_t *w, const void *node) {
  const idl_location_t *loc = idl_location(node);
  if (loc == NULL || loc->first.source == NULL || loc->first.source->path == NULL) return NULL;
  const char *path = loc->first.source->path->name;
  size_t n = strlen(w->base_dir);
  if (strncmp(path, w->base_dir, n) != 0 || path[n] != '/') return NULL;
  return path + n + 1;
}

static bool element_type(const walk_t *w, const void *user, const void *ts, ovw_type_t *out,
                         char *name, size_t size) {
  memset(out, 0, sizeof *out);
  switch (idl_type(ts)) {
    case IDL_BOOL: out->kind = OVW_BOOL; return true;
    case IDL_OCTET: out->kind = OVW_OCTET; return true;
    case IDL_INT8: out->kind = OVW_INT8; return true;
    case IDL_UINT8: out->kind = OVW_UINT8; return true;
    case IDL_SHORT: case IDL_INT16: out->kind = OVW_INT16; return true;
    case IDL_USHORT: case IDL_UINT16: out->kind = OVW_UINT16; return true;
    case IDL_LONG: case IDL_INT32: out->kind = OVW_INT32; return true;
    case IDL_ULONG: case IDL_UINT32: out->kind = OVW_UINT32; return true;
    case IDL_LLONG: case IDL_INT64: out->kind = OVW_INT64; return true;
    case IDL_ULLONG: case IDL_UINT64: out->kind = OVW_UINT64; return true;
    case IDL_FLOAT: out->kind = OVW_FLOAT; return true;
    case IDL_DOUBLE: out->kind = OVW_DOUBLE; return true;
    case IDL_STRING:
      out->kind = OVW_STRING;
      out->string_bound = idl_bound(ts);
      return true;
    case IDL_STRUCT: {
      char scope[NAME_MAX_LENGTH];
      if (scope_of(ts, scope, sizeof scope) < 0) return fail(w, user, "scope too deep");
      int n = snprintf(name, size, "%s::%s", scope, idl_identifier(ts));
      if (n < 0 || (size_t)n >= size) return fail(w, user, "type name too long");
      out->kind = OVW_STRUCT;
      out->struct_name = name;
      return true;
    }
    default:
      return fail(w, user, "unsupported type (%s): use boolean, octet, (u)int8..64, float, "
                  "double, string, string<N>, a struct, or arrays or sequences of these",
                  idl_construct(ts));
  }
}

static bool walk_member(const walk_t *w, const idl_member_t *m) {
  if (m->key.value || m->optional.value || m->external.value) {
    return fail(w, m, "@key, @optional and @external members are not supported");
  }
  const void *ts = m->type_spec;
  ovw_shape_t shape = OVW_SINGLE;
  uint32_t bound = 0;
  if (idl_is_sequence(ts)) {
    shape = OVW_SEQUENCE;
    bound = ((const idl_sequence_t *)ts)->maximum;
    ts = ((const idl_sequence_t *)ts)->type_spec;
    if (idl_is_sequence(ts)) return fail(w, m, "sequences of sequences are not supported");
    if (idl_is_bounded_string(ts)) {
      return fail(w, m, "sequences of bounded strings are not supported");
    }
  }
  ovw_type_t type;
  char name[NAME_MAX_LENGTH];
  if (!element_type(w, m, ts, &type, name, sizeof name)) return false;
  const idl_declarator_t *d;
  IDL_FOREACH(d, m->declarators) {
    if (!idl_is_array(d)) {
      ovw_sink_add_member(w->sink, idl_identifier(d), type, shape, bound);
      continue;
    }
    if (shape == OVW_SEQUENCE) return fail(w, d, "arrays of sequences are not supported");
    if (type.kind == OVW_STRING) {
      /* fastddsgen 2.3 serializes them but does not deserialize them (its Cdr code skips them). */
      return fail(w, d, "arrays of strings are not supported (fastddsgen 2.3 cannot read them): "
                  "use sequence<string, N>");
    }
    size_t dimensions = 0;
    const void *e;
    IDL_FOREACH(e, d->const_expr) ++dimensions;
    if (dimensions != 1) return fail(w, d, "multi-dimensional arrays are not supported");
    ovw_sink_add_member(w->sink, idl_identifier(d), type, OVW_ARRAY, idl_array_size(d));
  }
  return true;
}

static bool walk_struct(const walk_t *w, const idl_struct_t *s) {
  char scope[NAME_MAX_LENGTH];
  const int depth = scope_of(s, scope, sizeof scope);
  if (!in_package_msg(scope, depth, true)) {
    return fail(w, s, "struct %s must be declared in module <package>::msg (the ROS 2 layout)",
                idl_identifier(s));
  }
  if (s->inherit_spec != NULL) return fail(w, s, "struct inheritance is not supported");
  const char *file = relative_file(w, s);
  if (file == NULL) return fail(w, s, "file is not below the IDL root (-b %s)", w->base_dir);
  const bool topic = s->nested.annotation != NULL && !s->nested.value;  /* @topic */
  ovw_sink_add_struct(w->sink, scope, idl_identifier(s), file, topic);
  const idl_member_t *m;
  IDL_FOREACH(m, s->members) {
    if (!walk_member(w, m)) return false;
  }
  return true;
}

/* A floating-point literal that reads back as v, always with a '.' or an exponent. */
static bool format_real(const walk_t *w, const void *c, double v, int digits, char *out,
                        size_t size) {
  if (!isfinite(v)) return fail(w, c, "non-finite constants are not supported");
  snprintf(out, size, "%.*g", digits, v);
  if (strpbrk(out, ".e") == NULL) strncat(out, ".0", size - strlen(out) - 1);
  return true;
}

static bool format_string(const walk_t *w, const void *c, const char *s, char *out, size_t size) {
  size_t used = 0;
  out[used++] = '"';
  for (; *s != '\0'; ++s) {
    if (used + 6 >= size) return fail(w, c, "string constant too long");
    const unsigned char ch = (unsigned char)*s;
    if (ch == '"' || ch == '\\') {
      out[used++] = '\\';
      out[used++] = (char)ch;
    } else if (ch < 0x20 || ch >= 0x7f) {
      used += (size_t)snprintf(out + used, size - used, "\\%03o", ch);
    } else {
      out[used++] = (char)ch;
    }
  }
  out[used++] = '"';
  out[used] = '\0';
  return true;
}

static bool format_literal(const walk_t *w, const idl_const_t *c, ovw_kind_t kind, char *out,
                           size_t size) {
  const idl_literal_t *lit = (const idl_literal_t *)c->const_expr;
  if (!idl_is_literal(lit)) return fail(w, c, "unsupported constant value");
  switch (kind) {
    case OVW_BOOL: snprintf(out, size, "%s", lit->value.bln ? "true" : "false"); return true;
    case OVW_OCTET: case OVW_UINT8: snprintf(out, size, "%" PRIu8, lit->value.uint8); return true;
    case OVW_INT8: snprintf(out, size, "%" PRId8, lit->value.int8); return true;
    case OVW_INT16: snprintf(out, size, "%" PRId16, lit->value.int16); return true;
    case OVW_UINT16: snprintf(out, size, "%" PRIu16, lit->value.uint16); return true;
    case OVW_INT32: snprintf(out, size, "%" PRId32, lit->value.int32); return true;
    case OVW_UINT32: snprintf(out, size, "%" PRIu32, lit->value.uint32); return true;
    case OVW_INT64: snprintf(out, size, "%" PRId64, lit->value.int64); return true;
    case OVW_UINT64: snprintf(out, size, "%" PRIu64, lit->value.uint64); return true;
    case OVW_FLOAT: return format_real(w, c, lit->value.flt, 9, out, size);
    case OVW_DOUBLE: return format_real(w, c, lit->value.dbl, 17, out, size);
    case OVW_STRING: return format_string(w, c, lit->value.str, out, size);
    case OVW_STRUCT: break;
  }
  return fail(w, c, "unsupported constant type");
}

static bool walk_const(const walk_t *w, const idl_const_t *c) {
  char scope[NAME_MAX_LENGTH];
  const int depth = scope_of(c, scope, sizeof scope);
  if (!in_package_msg(scope, depth, false)) {
    return fail(w, c, "constant %s must be declared in module <package>::msg or below it",
                idl_identifier(c));
  }
  ovw_type_t type;
  char name[NAME_MAX_LENGTH];
  char value[NAME_MAX_LENGTH];
  if (!element_type(w, c, c->type_spec, &type, name, sizeof name)) return false;
  if (!format_literal(w, c, type.kind, value, sizeof value)) return false;
  const char *file = relative_file(w, c);
  if (file == NULL) return fail(w, c, "file is not below the IDL root (-b %s)", w->base_dir);
  ovw_sink_add_constant(w->sink, scope, idl_identifier(c), type, value, file);
  return true;
}

static bool walk_definitions(const walk_t *w, const void *list) {
  const void *node;
  IDL_FOREACH(node, list) {
    bool ok = true;
    if (idl_is_module(node)) {
      ok = walk_definitions(w, ((const idl_module_t *)node)->definitions);
    } else if (idl_is_struct(node)) {
      ok = walk_struct(w, (const idl_struct_t *)node);
    } else if (idl_is_const(node)) {
      ok = walk_const(w, (const idl_const_t *)node);
    } else {
      ok = fail(w, node, "unsupported declaration (%s): use modules, structs and constants",
                idl_construct(node));
    }
    if (!ok) return false;
  }
  return true;
}

int generate(const idl_pstate_t *pstate, const idlc_generator_config_t *config) {
  if (config->base_dir == NULL || config->output_dir == NULL) {
    fprintf(stderr, "overwatch_idlgen: -b <IDL root> and -o <output directory> are required\n");
    return -1;
  }
  walk_t w = {pstate, NULL, {0}};
  snprintf(w.base_dir, sizeof w.base_dir, "%s", config->base_dir);
  for (size_t n = strlen(w.base_dir); n > 1 && w.base_dir[n - 1] == '/'; --n) {
    w.base_dir[n - 1] = '\0';
  }
  w.sink = ovw_sink_create();
  int rc = -1;
  if (w.sink != NULL && walk_definitions(&w, pstate->root)) {
    rc = ovw_sink_generate(w.sink, config->output_dir, g_namespace, g_parts);
  }
  ovw_sink_destroy(w.sink);
  return rc;
}

const idlc_option_t **generator_options(void) {
  static const idlc_option_t ns = {
      IDLC_STRING, {.string = &g_namespace}, 'N', "", "<namespace>",
      "C++ namespace of the vendor-neutral structs (default: overwatch::msgs)."};
  static const idlc_option_t parts = {
      IDLC_STRING, {.string = &g_parts}, 'P', "", "<parts>",
      "Comma-separated parts to write: mirrors, samples, fastdds, cyclone (default: all)."};
  static const idlc_option_t *options[] = {&ns, &parts, NULL};
  return options;
}
