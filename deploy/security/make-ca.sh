#!/usr/bin/env bash
# deploy/security/make-ca.sh — DDS Security keystore for an asymov team (openssl only).
#
# Usage:
#   make-ca.sh KEYSTORE init [--days N] [--domains MIN-MAX]
#       a project CA (EC P-256, identity and permissions CA in one) and the signed governance
#       document: no unauthenticated participant, join access control, discovery, liveliness and
#       every topic's metadata and data encrypted (AES-GCM), read and write access control.
#   make-ca.sh KEYSTORE identity NAME ROLE [--id ID] [--servers PATTERN] [--ros2] [--days N]
#                                      [--not-before YYYYMMDDHHMMSSZ --not-after YYYYMMDDHHMMSSZ]
#       an enclave KEYSTORE/enclaves/NAME (SROS2 layout: cert.pem, key.pem, identity_ca.cert.pem,
#       permissions_ca.cert.pem, governance.p7s, permissions.xml, permissions.p7s) for the process
#       run with --id ID (repeatable; default NAME and NAME-*, '*' matching anything). ROLE:
#         coordinator     serves plan requests on asymov/rpc/ID/*, sends work to workers, publishes
#                         presence and progress; --ros2 adds the ROS 2 topics (rt/asymov/*)
#         roadmap-worker  answers requests on asymov/rpc/ID/* and announces itself; nothing else
#         task-worker     the same, for the task worker
#         client          sends plan requests to coordinators matching PATTERN (--servers, default
#                         'coordinator*') and reads their replies, presence and progress
#         ros2-node       a ROS 2 node: reads rt/asymov/*, sends rt/asymov/plan_request
#       Run it again to rotate the identity (new key and certificate, same grant).
#   make-ca.sh KEYSTORE team [--workers N] [--task-workers M] [--days N]
#       init (if needed) and the identities of a default team: coordinator, roadmap-1..N (N=2),
#       task-1..M (M=1), client.
# Processes use an enclave with --security KEYSTORE/enclaves/NAME (or ASYMOV_SECURITY). See
# docs/security.md.
set -euo pipefail

die() { echo "make-ca.sh: $*" >&2; exit 1; }
usage() { sed -n '2,29p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

[[ $# -ge 2 ]] || { usage >&2; exit 1; }
command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"
keystore="$1"
command="$2"
shift 2

days=3650
domains="0-232"
ca_dir="$keystore/private/ca"
ca_key="$keystore/private/ca.key.pem"
ca_cert="$keystore/public/ca.cert.pem"
governance_xml="$keystore/public/governance.xml"
governance_p7s="$keystore/public/governance.p7s"

# YYYY-MM-DDTHH:MM:SS of "now + $1 days" (UTC), for the permissions' validity.
iso_in_days() { date -u -d "@$(($(date -u +%s) + $1 * 86400))" +%Y-%m-%dT%H:%M:%S; }
# YYYYMMDDHHMMSSZ -> YYYY-MM-DDTHH:MM:SS
iso_of() { echo "${1:0:4}-${1:4:2}-${1:6:2}T${1:8:2}:${1:10:2}:${1:12:2}"; }

sign() {  # sign XML P7S: S/MIME, detached, text, as Fast DDS and SROS2 read it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$ca_cert" -inkey "$ca_key" 2>/dev/null ||
    die "cannot sign $1"
}

domain_xml() {
  local min="${domains%-*}" max="${domains#*-}"
  [[ "$min" =~ ^[0-9]+$ && "$max" =~ ^[0-9]+$ && "$min" -le "$max" ]] ||
    die "--domains '$domains': expected MIN-MAX (e.g. 0-232)"
  echo "<domains><id_range><min>$min</min><max>$max</max></id_range></domains>"
}

init() {
  mkdir -p "$keystore/public" "$keystore/private" "$keystore/enclaves" "$ca_dir/newcerts"
  chmod 700 "$keystore/private"
  if [[ ! -f "$ca_key" ]]; then
    openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$ca_key" 2>/dev/null
    chmod 600 "$ca_key"
    openssl req -x509 -new -key "$ca_key" -sha256 -days "$days" -subj "/O=asymov/CN=asymov CA" \
      -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
      -out "$ca_cert" || die "cannot create the CA certificate"
    : >"$ca_dir/index.txt"
    echo 1000 >"$ca_dir/serial"
    cat >"$ca_dir/openssl.cnf" <<EOF
[ ca ]
default_ca = asymov_ca
[ asymov_ca ]
dir = $ca_dir
database = \$dir/index.txt
new_certs_dir = \$dir/newcerts
serial = \$dir/serial
certificate = $ca_cert
private_key = $ca_key
default_md = sha256
policy = policy_any
unique_subject = no
copy_extensions = none
x509_extensions = identity_ext
[ policy_any ]
organizationName = supplied
commonName = supplied
[ identity_ext ]
basicConstraints = critical,CA:FALSE
keyUsage = critical,digitalSignature,keyAgreement
EOF
    echo "make-ca.sh: CA $ca_cert"
  fi
  cat >"$governance_xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- asymov DDS Security governance (deploy/security/make-ca.sh): only authenticated participants
     join; discovery, liveliness, metadata and data of every topic are encrypted; reading and
     writing any topic needs a grant in the participant's signed permissions. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $(domain_xml)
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
  sign "$governance_xml" "$governance_p7s"
}

topics() {  # topics T... as <topic> elements
  local t
  echo "<topics>"
  for t in "$@"; do echo "            <topic>$t</topic>"; done
  echo "          </topics>"
}

identity() {
  [[ $# -ge 2 ]] || die "identity needs NAME ROLE"
  local name="$1" role="$2"
  shift 2
  local ids=() servers="coordinator*" ros2=0 not_before="" not_after=""
  while [[ $# -gt 0 ]]; do
    case "$1" in
      --id) ids+=("$2"); shift 2 ;;
      --servers) servers="$2"; shift 2 ;;
      --ros2) ros2=1; shift ;;
      --days) days="$2"; shift 2 ;;
      --not-before) not_before="$2"; shift 2 ;;
      --not-after) not_after="$2"; shift 2 ;;
      *) die "identity: unknown option '$1'" ;;
    esac
  done
  [[ "$name" =~ ^[A-Za-z0-9._-]+$ ]] || die "identity name '$name': letters, digits, '.', '_', '-' only"
  # The process ids the grant covers: NAME itself and NAME-<anything> (deploy/launch.sh and the
  # defaults append "-<pid>") unless --id says otherwise.
  [[ ${#ids[@]} -gt 0 ]] || ids=("$name" "$name-*")
  local id
  for id in "${ids[@]}"; do
    [[ "$id" =~ ^[A-Za-z0-9._*-]+$ ]] || die "--id '$id': letters, digits, '.', '_', '-', '*' only"
  done
  [[ -f "$ca_key" && -f "$governance_p7s" ]] || die "$keystore has no CA: run 'make-ca.sh $keystore init' first"
  if [[ -n "$not_before$not_after" ]]; then
    [[ "$not_before" =~ ^[0-9]{14}Z$ && "$not_after" =~ ^[0-9]{14}Z$ ]] ||
      die "--not-before and --not-after go together, as YYYYMMDDHHMMSSZ"
  fi
  local publish=() subscribe=()
  case "$role" in
    coordinator)
      publish=("asymov/rpc/*/request" "asymov/rpc/*/cancel" "asymov/presence" "asymov/plan_progress")
      subscribe=("asymov/rpc/*/reply" "asymov/presence")
      for id in "${ids[@]}"; do
        publish+=("asymov/rpc/$id/reply" "asymov/watchdog/$id-*")
        subscribe+=("asymov/rpc/$id/request" "asymov/rpc/$id/cancel" "asymov/watchdog/$id-*")
      done
      if [[ $ros2 == 1 ]]; then
        publish+=("rt/asymov/*" "rr/asymov/*" "ros_discovery_info")
        subscribe+=("rt/asymov/plan_request" "rq/asymov/*")
      fi
      ;;
    roadmap-worker | task-worker)
      publish=("asymov/presence")
      subscribe=("asymov/presence")
      for id in "${ids[@]}"; do
        publish+=("asymov/rpc/$id/reply" "asymov/watchdog/$id-*")
        subscribe+=("asymov/rpc/$id/request" "asymov/rpc/$id/cancel" "asymov/watchdog/$id-*")
      done
      ;;
    client)
      publish=("asymov/rpc/$servers/request" "asymov/rpc/$servers/cancel")
      subscribe=("asymov/rpc/$servers/reply" "asymov/presence" "asymov/plan_progress")
      ;;
    ros2-node)
      publish=("rt/asymov/plan_request" "rq/asymov/*")
      subscribe=("rt/asymov/*" "rr/asymov/*")
      ;;
    *) die "unknown role '$role' (coordinator, roadmap-worker, task-worker, client, ros2-node)" ;;
  esac

  local dir="$keystore/enclaves/$name"
  mkdir -p "$dir"
  local key="$dir/key.pem" csr="$dir/cert.csr" cert="$dir/cert.pem"
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$key.new" 2>/dev/null
  chmod 600 "$key.new"
  openssl req -new -key "$key.new" -subj "/O=asymov/CN=$name" -out "$csr" 2>/dev/null
  local dates=(-days "$days")
  if [[ -n "$not_before" ]]; then dates=(-startdate "$not_before" -enddate "$not_after"); fi
  openssl ca -batch -notext -config "$ca_dir/openssl.cnf" "${dates[@]}" -in "$csr" -out "$cert.new" \
    2>"$dir/ca.log" || { cat "$dir/ca.log" >&2; die "cannot sign the certificate of $name"; }
  rm -f "$csr" "$dir/ca.log"
  mv "$key.new" "$key"
  mv "$cert.new" "$cert"
  # The grant's subject is the certificate's, as OpenSSL prints it in RFC 2253 order.
  local subject
  subject="$(openssl x509 -in "$cert" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  local from until
  if [[ -n "$not_before" ]]; then
    from="$(iso_of "$not_before")"
    until="$(iso_of "$not_after")"
  else
    from="$(date -u +%Y-%m-%dT%H:%M:%S -d '-1 hour')"
    until="$(iso_in_days "$days")"
  fi
  cat >"$dir/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- asymov DDS Security permissions of '$name' (role $role, process ids ${ids[*]}), written by
     deploy/security/make-ca.sh. Anything not allowed here is denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$subject</subject_name>
      <validity>
        <not_before>$from</not_before>
        <not_after>$until</not_after>
      </validity>
      <allow_rule>
        $(domain_xml)
        <publish>
          $(topics "${publish[@]}")
        </publish>
        <subscribe>
          $(topics "${subscribe[@]}")
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  cp "$ca_cert" "$dir/identity_ca.cert.pem"
  cp "$ca_cert" "$dir/permissions_ca.cert.pem"
  cp "$governance_p7s" "$dir/governance.p7s"
  echo "make-ca.sh: enclave $dir ($role, ids ${ids[*]})"
}

case "$command" in
  init)
    while [[ $# -gt 0 ]]; do
      case "$1" in
        --days) days="$2"; shift 2 ;;
        --domains) domains="$2"; shift 2 ;;
        *) die "init: unknown option '$1'" ;;
      esac
    done
    init
    ;;
  identity)
    identity "$@"
    ;;
  team)
    workers=2
    task_workers=1
    while [[ $# -gt 0 ]]; do
      case "$1" in
        --workers) workers="$2"; shift 2 ;;
        --task-workers) task_workers="$2"; shift 2 ;;
        --days) days="$2"; shift 2 ;;
        *) die "team: unknown option '$1'" ;;
      esac
    done
    [[ -f "$ca_key" ]] || init
    identity coordinator coordinator
    for ((i = 1; i <= workers; ++i)); do identity "roadmap-$i" roadmap-worker; done
    for ((i = 1; i <= task_workers; ++i)); do identity "task-$i" task-worker; done
    identity client client
    ;;
  -h | --help) usage ;;
  *) usage >&2; exit 1 ;;
esac
