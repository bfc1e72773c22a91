#!/usr/bin/env bash
# Creates everything DDS Security needs for the servo system, with openssl:
#   OUT/identity_ca.pem         the CA that signs every participant's certificate
#   OUT/permissions_ca.pem      the CA that signs governance and permissions
#   OUT/governance_sign.p7s     governance, topic data signed (GMAC)
#   OUT/governance_encrypt.p7s  governance, topic data encrypted (AES-GCM)
#   OUT/ROLE/cert.pem key.pem permissions.p7s   one identity a role
# The CA keys stay in OUT/private/ (keep them off the servo hosts).
#
# Usage: make_credentials.sh OUT [--days N] [--role ROLE --not-before YYMMDDHHMMSSZ --not-after YYMMDDHHMMSSZ]
#   Without --role: both CAs, both governance documents and every role.
#   With --role: only that role's identity, reusing OUT's CAs (tests use it
#   to make an expired certificate).
set -euo pipefail

usage() { sed -n 2,14p "$0" >&2; exit 2; }
[ $# -ge 1 ] || usage
out=$1; shift
days=3650
only_role=""
not_before=""
not_after=""
while [ $# -gt 0 ]; do
  case $1 in
    --days) days=$2; shift 2 ;;
    --role) only_role=$2; shift 2 ;;
    --not-before) not_before=$2; shift 2 ;;
    --not-after) not_after=$2; shift 2 ;;
    *) usage ;;
  esac
done

# Domains the grants and governance cover: every domain id the project uses
# (tests pick their own, 0 to 230; Fast DDS allows at most 232).
readonly domain_min=0 domain_max=230
readonly org="O=Servo"

# What each role publishes and subscribes, exactly (see common/dds/topics.h and
# the services). Every service publishes its ServiceStatus heartbeat.
readonly all_topics="servo/rig/state servo/rig/command servo/observer/estimate servo/reference \
servo/supervisor/status servo/operator/command servo/service/status servo/controller/*/output"
declare -A publishes subscribes
publishes[rig]="servo/rig/state servo/service/status"
subscribes[rig]="servo/rig/command servo/service/status"
publishes[observer]="servo/observer/estimate servo/service/status"
subscribes[observer]="servo/rig/state"
publishes[controller]="servo/controller/*/output servo/service/status"
subscribes[controller]="servo/rig/state servo/reference servo/observer/estimate servo/supervisor/status"
publishes[supervisor]="servo/reference servo/rig/command servo/supervisor/status servo/service/status"
subscribes[supervisor]="servo/rig/state servo/operator/command servo/controller/*/output servo/observer/estimate"
publishes[recorder]="servo/service/status"
subscribes[recorder]="$all_topics"
# servoctl: commands, and reads everything (status, watch, echo of any topic).
publishes[operator]="servo/operator/command"
subscribes[operator]="$all_topics"
publishes[monitor]=""
subscribes[monitor]="$all_topics"
# servo-launch: collects every topic of a run, and announces itself.
publishes[launch]="servo/service/status"
subscribes[launch]="$all_topics"
# servo-node: rig, observer, controllers and supervisor in one process.
publishes[node]="${publishes[rig]} ${publishes[observer]} ${publishes[controller]} ${publishes[supervisor]}"
subscribes[node]="${subscribes[rig]} ${subscribes[observer]} ${subscribes[controller]} ${subscribes[supervisor]}"
readonly roles="rig observer controller supervisor recorder operator monitor launch node"

mkdir -p "$out/private"
chmod 700 "$out/private"
ca_dir="$out/private/ca_db"

# A minimal `openssl ca` database: unlike `x509 -req`, it takes explicit
# start and end dates.
init_ca_db() {
  mkdir -p "$ca_dir/new"
  [ -f "$ca_dir/index.txt" ] || : > "$ca_dir/index.txt"
  [ -f "$ca_dir/serial" ] || openssl rand -hex 16 > "$ca_dir/serial"
  cat > "$ca_dir/ca.cnf" <<CNF
[ ca ]
default_ca = identity_ca
[ identity_ca ]
database = $ca_dir/index.txt
new_certs_dir = $ca_dir/new
serial = $ca_dir/serial
certificate = $out/identity_ca.pem
private_key = $out/private/identity_ca_key.pem
default_md = sha256
policy = anything
unique_subject = no
copy_extensions = none
x509_extensions = participant
[ anything ]
commonName = supplied
organizationName = optional
[ participant ]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
CNF
}

make_ca() {  # NAME CN
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/private/$1_key.pem"
  openssl req -x509 -new -sha256 -key "$out/private/$1_key.pem" -days "$days" \
    -subj "/$org/CN=$2" -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" -out "$out/$1.pem"
}

# S/MIME-sign a document with the permissions CA, as DDS:Access:Permissions expects.
sign_document() {  # XML P7S
  openssl smime -sign -text -in "$1" -out "$2" -signer "$out/permissions_ca.pem" \
    -inkey "$out/private/permissions_ca_key.pem"
}

# SIGN: every submessage of the servo topics, payload included, carries a
# GMAC (metadata_protection_kind covers the whole DATA submessage); the
# payload itself is not re-encoded (data_protection_kind NONE): Fast DDS
# 2.9.1's data_protection_kind SIGN fails to decode its own payloads
# ("Error decoding encoded payload"; nothing is delivered). ENCRYPT: both
# AES-GCM.
write_governance() {  # PROTECTION(SIGN|ENCRYPT) XML
  local data=$1
  [ "$1" = SIGN ] && data=NONE
  cat > "$2" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>$1</discovery_protection_kind>
      <liveliness_protection_kind>$1</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>servo/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$1</metadata_protection_kind>
          <data_protection_kind>$data</data_protection_kind>
        </topic_rule>
        <!-- Any other topic: access controlled too, and no grant names one. -->
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>$1</metadata_protection_kind>
          <data_protection_kind>$data</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
}

topics_xml() {  # TOPICS...
  for topic in "$@"; do printf '            <topic>%s</topic>\n' "$topic"; done
}

write_permissions() {  # ROLE XML NOT_BEFORE NOT_AFTER (ISO 8601)
  local role=$1
  # shellcheck disable=SC2086  # word splitting of the topic lists is meant
  {
    cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="servo_$role">
      <subject_name>$org,CN=$role</subject_name>
      <validity><not_before>$3</not_before><not_after>$4</not_after></validity>
      <allow_rule>
        <domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>
XML
    if [ -n "${publishes[$role]}" ]; then
      echo "        <publish><topics>"
      topics_xml ${publishes[$role]}
      echo "        </topics></publish>"
    fi
    if [ -n "${subscribes[$role]}" ]; then
      echo "        <subscribe><topics>"
      topics_xml ${subscribes[$role]}
      echo "        </topics></subscribe>"
    fi
    cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } > "$2"
}

make_identity() {  # ROLE
  local role=$1 dir="$out/$1"
  [ -n "${publishes[$role]+x}" ] || { echo "unknown role '$role' (roles: $roles)" >&2; exit 2; }
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  chmod 600 "$dir/key.pem"
  openssl req -new -sha256 -key "$dir/key.pem" -subj "/$org/CN=$role" -out "$dir/cert.csr"
  local dates=(-days "$days")
  if [ -n "$not_before" ] || [ -n "$not_after" ]; then
    dates=(-startdate "${not_before:?--not-before too}" -enddate "${not_after:?--not-after too}")
  fi
  openssl ca -batch -notext -config "$ca_dir/ca.cnf" "${dates[@]}" -in "$dir/cert.csr" \
    -out "$dir/cert.pem" 2> "$dir/ca.log" || { cat "$dir/ca.log" >&2; exit 1; }
  rm -f "$dir/cert.csr" "$dir/ca.log"
  # The grant is valid as long as the certificate.
  local from to
  from=$(date -u -d "$(openssl x509 -in "$dir/cert.pem" -noout -startdate | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S)
  to=$(date -u -d "$(openssl x509 -in "$dir/cert.pem" -noout -enddate | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S)
  write_permissions "$role" "$dir/permissions.xml" "$from" "$to"
  sign_document "$dir/permissions.xml" "$dir/permissions.p7s"
}

if [ -z "$only_role" ]; then
  make_ca identity_ca "Servo Identity CA"
  make_ca permissions_ca "Servo Permissions CA"
  init_ca_db
  for protection in SIGN ENCRYPT; do
    lower=$(echo "$protection" | tr 'A-Z' 'a-z')
    write_governance "$protection" "$out/governance_$lower.xml"
    sign_document "$out/governance_$lower.xml" "$out/governance_$lower.p7s"
  done
  for role in $roles; do make_identity "$role"; done
else
  [ -f "$out/identity_ca.pem" ] || { echo "$out/identity_ca.pem: missing (create the CAs first)" >&2; exit 1; }
  init_ca_db
  make_identity "$only_role"
fi
echo "DDS Security credentials in $out: $( [ -z "$only_role" ] && echo "$roles" || echo "$only_role")"
