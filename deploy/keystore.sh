#!/usr/bin/env bash
# The DDS-Security keystore of overwatch (docs/security.md), in SROS2's layout, made with openssl.
#
#   deploy/keystore.sh create DIR [--team r4,r5] [--days N] [--valid-from YYYY-MM-DD]
#                                 [--domains LO-HI] [--table FILE] [--force]
#   deploy/keystore.sh list DIR
#
# create: an identity CA and a permissions CA (prime256v1 EC keys), the governance (signed),
#   and one enclave per node of the team, each with its certificate, key and signed
#   permissions from the table (default deploy/keystore_permissions.tsv): /<robot>/bridge,
#   /<robot>/behavior for every robot, /world, /map_server, /tools/cli (read-only).
#   --days N (default 365) and --valid-from DATE (default now, UTC) bound the enclaves'
#   certificates and permissions (a past window makes an expired keystore, for tests);
#   --domains (default 0-230) are the DDS domains the governance and permissions cover (Cyclone's
#   parser refuses ids over 230 in them, so secure domains stop there).
#   An existing keystore made with the same arguments is left as it is (exit 0); one made
#   with other arguments is refused (exit 1) unless --force, which makes a new one.
# list: the enclaves of a keystore, one a line.
# Exit codes: 0 done, 1 refused or openssl failed, 2 bad arguments.
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; }
bad() { echo "keystore: $*" >&2; exit 2; }

# --- arguments ---------------------------------------------------------------------------
cmd="${1:-}"
case "$cmd" in
  -h|--help) usage; exit 0 ;;
  create|list) shift ;;
  "") bad "a command is required: create or list (see --help)" ;;
  *) bad "unknown command '$cmd'; allowed: create, list" ;;
esac
dir="${1:-}"
[ -n "$dir" ] && [[ "$dir" != -* ]] || bad "$cmd: the keystore DIR is required (see --help)"
shift
if [ "$cmd" = list ]; then
  [ $# -eq 0 ] || bad "list: unexpected argument '$1'"
  [ -d "$dir/enclaves" ] || { echo "keystore: $dir: not a keystore (no enclaves/)" >&2; exit 1; }
  (cd "$dir/enclaves" && find . -name permissions.p7s -printf '/%h\n' | sed 's#^/\./#/#' | sort)
  exit 0
fi

team="r4,r5" days=365 valid_from="" domains="0-230" table="$HERE/keystore_permissions.tsv"
force=0
while [ $# -gt 0 ]; do
  case "$1" in
    --force) force=1; shift; continue ;;
    --team|--days|--valid-from|--domains|--table)
      [ $# -ge 2 ] || bad "option '$1' needs a value" ;;
    -h|--help) usage; exit 0 ;;
    *) bad "unknown option '$1' (see --help)" ;;
  esac
  case "$1" in
    --team) team="$2" ;;
    --days) days="$2" ;;
    --valid-from) valid_from="$2" ;;
    --domains) domains="$2" ;;
    --table) table="$2" ;;
  esac
  shift 2
done
[[ "$team" =~ ^[a-z][a-z0-9_]{0,31}(,[a-z][a-z0-9_]{0,31})*$ ]] ||
  bad "--team '$team': expected robot names [a-z][a-z0-9_]* separated by commas"
IFS=',' read -r -a robots <<<"$team"
[ "$(printf '%s\n' "${robots[@]}" | sort -u | wc -l)" -eq "${#robots[@]}" ] ||
  bad "--team '$team': a robot is named twice"
[[ "$days" =~ ^[1-9][0-9]{0,4}$ ]] || bad "--days '$days': expected an integer in [1, 99999]"
if [ -n "$valid_from" ]; then
  [[ "$valid_from" =~ ^[0-9]{4}-[0-9]{2}-[0-9]{2}$ ]] && date -u -d "$valid_from" >/dev/null 2>&1 ||
    bad "--valid-from '$valid_from': expected a date YYYY-MM-DD"
fi
[[ "$domains" =~ ^([0-9]{1,3})-([0-9]{1,3})$ ]] &&
  [ "${BASH_REMATCH[1]}" -le "${BASH_REMATCH[2]}" ] && [ "${BASH_REMATCH[2]}" -le 230 ] ||
  bad "--domains '$domains': expected LO-HI with 0 <= LO <= HI <= 230"
domain_lo="${BASH_REMATCH[1]}" domain_hi="${BASH_REMATCH[2]}"
[ -f "$table" ] && [ -r "$table" ] || bad "--table '$table': no such readable file"
command -v openssl >/dev/null || { echo "keystore: openssl is not installed" >&2; exit 1; }

# --- the window and the idempotence record -----------------------------------------------
if [ -n "$valid_from" ]; then start_epoch=$(date -u -d "$valid_from" +%s); else start_epoch=$(date -u +%s); fi
end_epoch=$((start_epoch + days * 86400))
# What makes two keystores the same (the time of day of "now" does not).
record="team=$team days=$days valid_from=${valid_from:-now} domains=$domains table=$(sha256sum <"$table" | cut -c1-16)"
if [ -e "$dir" ] && [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then
  if [ -f "$dir/keystore.conf" ] && [ "$(cat "$dir/keystore.conf")" = "$record" ] && [ "$force" -eq 0 ]; then
    echo "keystore: $dir is up to date ($record); nothing done"
    exit 0
  fi
  if [ "$force" -eq 0 ]; then
    echo "keystore: $dir exists, made with other arguments ($(cat "$dir/keystore.conf" 2>/dev/null ||
      echo 'not by this script')); --force replaces it" >&2
    exit 1
  fi
  [ -f "$dir/keystore.conf" ] || {
    echo "keystore: $dir is not a keystore made by this script; not replacing it" >&2; exit 1; }
fi

# --- the table, expanded per enclave -----------------------------------------------------
# Prints "ENCLAVE ACCESS TOPIC" lines with every placeholder expanded; one bad line: exit 2.
expand_table() {
  awk -v team="$team" -v file="$table" '
    function fail(msg) { printf "keystore: %s:%d: %s\n", file, NR, msg > "/dev/stderr"; bad = 1; exit 2 }
    function sides(enc, acc, t,   s) {
      if (index(t, "<side>") == 0) { print enc, acc, t; return }
      s = t; gsub(/<side>/, "left", s); print enc, acc, s
      s = t; gsub(/<side>/, "right", s); print enc, acc, s
    }
    function topic(enc, acc, t, robot,   i, u) {
      if (index(t, "<teammate>") > 0) {
        if (robot == "") fail("<teammate> needs <robot> in the enclave")
        for (i = 1; i <= n; i++) if (r[i] != robot) { u = t; gsub(/<teammate>/, r[i], u); sides(enc, acc, u) }
      } else sides(enc, acc, t)
    }
    BEGIN { n = split(team, r, ",") }
    /^[ \t]*(#|$)/ { next }
    {
      if (NF != 3) fail("expected ENCLAVE ACCESS TOPIC, got " NF " fields")
      if ($2 != "publish" && $2 != "subscribe") fail("access \"" $2 "\": allowed publish, subscribe")
      if ($1 !~ /^(\/[a-z<][a-z0-9_<>]*)+$/) fail("enclave \"" $1 "\": expected /name[/name...]")
      if ($3 ~ /[<>]/ && $3 !~ /^([^<>]|<robot>|<teammate>|<side>)*$/) fail("topic \"" $3 "\": unknown placeholder")
      if (index($1, "<robot>") > 0) {
        for (i = 1; i <= n; i++) {
          e = $1; gsub(/<robot>/, r[i], e); t = $3; gsub(/<robot>/, r[i], t); topic(e, $2, t, r[i])
        }
      } else if (index($3, "<robot>") > 0) {
        for (i = 1; i <= n; i++) { t = $3; gsub(/<robot>/, r[i], t); topic($1, $2, t, "") }
      } else topic($1, $2, $3, "")
    }' "$table"
}
rules=$(expand_table) || exit 2
enclaves=$(awk '{ print $1 }' <<<"$rules" | sort -u)
[ -n "$enclaves" ] || bad "--table '$table': no enclave in it"

# --- openssl -----------------------------------------------------------------------------
work=$(mktemp -d "${TMPDIR:-/tmp}/overwatch_keystore.XXXXXX")
trap 'rm -rf "$work"' EXIT
ks="$work/keystore"
mkdir -p "$ks/public" "$ks/private" "$ks/enclaves" "$work/ca/new"
chmod 700 "$ks/private"
ossl() { openssl "$@" 2>"$work/openssl.err" || {
  echo "keystore: openssl $1 failed: $(head -n 1 "$work/openssl.err")" >&2; exit 1; }; }
new_key() { ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1"; chmod 600 "$1"; }
asn1_time() { date -u -d "@$1" +%Y%m%d%H%M%SZ; }
xml_time() { date -u -d "@$1" +%Y-%m-%dT%H:%M:%S; }

# The CAs are valid from now on for at least the enclaves' window.
ca_days=$(( (end_epoch - $(date -u +%s)) / 86400 + 1 )); [ "$ca_days" -ge 1 ] || ca_days=1
for ca in identity_ca permissions_ca; do
  new_key "$ks/private/$ca.key.pem"
  ossl req -x509 -new -sha256 -key "$ks/private/$ca.key.pem" -days "$ca_days" \
    -subj "/O=overwatch/CN=overwatch ${ca/_/ }" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,digitalSignature,keyCertSign,cRLSign" \
    -out "$ks/public/$ca.cert.pem"
done
cat >"$work/ca/ca.cnf" <<EOF
[ ca ]
default_ca = enclave_ca
[ enclave_ca ]
database = $work/ca/index.txt
new_certs_dir = $work/ca/new
serial = $work/ca/serial
default_md = sha256
policy = enclave_policy
unique_subject = no
email_in_dn = no
[ enclave_policy ]
commonName = supplied
[ enclave_ext ]
basicConstraints = critical,CA:FALSE
keyUsage = critical,digitalSignature,keyAgreement
EOF
: >"$work/ca/index.txt"
openssl rand -hex 16 >"$work/ca/serial"

# Signs $1 (a document) as S/MIME with the permissions CA into $2 (DDS-Security 9.4.1.2.3).
smime_sign() {
  ossl smime -sign -text -in "$1" -out "$2" -signer "$ks/public/permissions_ca.cert.pem" \
    -inkey "$ks/private/permissions_ca.key.pem"
}

# Governance: unauthenticated participants refused, join access control, discovery and
# liveliness protected, every topic's data and metadata encrypted, read/write access control.
cat >"$ks/enclaves/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$domain_lo</min><max>$domain_hi</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
smime_sign "$ks/enclaves/governance.xml" "$ks/enclaves/governance.p7s"

# permissions_xml ENCLAVE: the permissions document of one enclave, from the expanded table.
permissions_xml() {
  local enclave="$1" access
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$enclave">
      <subject_name>CN=$enclave</subject_name>
      <validity>
        <not_before>$(xml_time "$start_epoch")</not_before>
        <not_after>$(xml_time "$end_epoch")</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>$domain_lo</min><max>$domain_hi</max></id_range></domains>
EOF
  for access in publish subscribe; do
    local topics
    topics=$(awk -v e="$enclave" -v a="$access" '$1 == e && $2 == a { print $3 }' <<<"$rules" | sort -u)
    [ -z "$topics" ] && continue
    echo "        <$access>"
    echo "          <topics>"
    while read -r t; do echo "            <topic>$t</topic>"; done <<<"$topics"
    echo "          </topics>"
    echo "        </$access>"
  done
  cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

for enclave in $enclaves; do
  e="$ks/enclaves${enclave}"
  mkdir -p "$e"
  new_key "$e/key.pem"
  ossl req -new -key "$e/key.pem" -subj "/CN=${enclave//\//\\/}" -out "$work/csr.pem"
  ossl ca -batch -config "$work/ca/ca.cnf" -cert "$ks/public/identity_ca.cert.pem" \
    -keyfile "$ks/private/identity_ca.key.pem" -in "$work/csr.pem" -out "$e/cert.pem" \
    -startdate "$(asn1_time "$start_epoch")" -enddate "$(asn1_time "$end_epoch")" \
    -extensions enclave_ext -notext -preserveDN
  permissions_xml "$enclave" >"$e/permissions.xml"
  smime_sign "$e/permissions.xml" "$e/permissions.p7s"
  # As SROS2: each enclave sees the CA certificates and the governance by relative links.
  up=$(realpath --relative-to="$e" "$ks")
  ln -s "$up/public/identity_ca.cert.pem" "$e/identity_ca.cert.pem"
  ln -s "$up/public/permissions_ca.cert.pem" "$e/permissions_ca.cert.pem"
  ln -s "$up/enclaves/governance.p7s" "$e/governance.p7s"
done
echo "$record" >"$ks/keystore.conf"

# Into place: the old keystore (with --force) goes only once the new one is complete.
mkdir -p "$(dirname "$dir")"
if [ -e "$dir" ]; then rm -rf "$dir"; fi
mv "$ks" "$dir"
echo "keystore: $dir: $(wc -w <<<"$enclaves") enclaves for team $team," \
  "valid $(xml_time "$start_epoch") to $(xml_time "$end_epoch") UTC, domains $domains"
