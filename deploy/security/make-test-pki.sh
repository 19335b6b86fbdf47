#!/usr/bin/env bash
# Creates a TEST public-key infrastructure for DDS Security on a contimo cell: a CA, identity certificates,
# and governance and permissions documents signed by that CA, plus one Fast DDS profile per identity
# (deploy/profiles/secure.xml with its paths pointing into OUTDIR). For tests and trials only: the CA key
# sits unencrypted next to the certificates. A real cell keeps its CA key offline.
#
#   deploy/security/make-test-pki.sh OUTDIR [NAME:ROLE ...]
#
# Roles (what the permissions document grants; anything else is denied):
#   service        contimod: subscribe requests, publish replies and status
#   motion-client  publish requests, subscribe its own replies (contimo_reply/NAME-*) and status
#   observer       subscribe status only
# Without NAME:ROLE arguments it makes the test set:
#   contimod:service client:motion-client mallory:motion-client observer:observer
#   expired:motion-client  (certificate valid 2020-01-01 .. 2020-01-02 only)
#   other-ca/client        (a complete second cell: its own CA, governance and permissions; a stranger)
# Layout of a cell (mount it at /etc/contimo/security in a container, with identity/ -> one NAME/ folder):
#   OUTDIR/identity_ca.pem permissions_ca.pem governance.xml governance.p7s ca/ (CA key: never mount it)
#   OUTDIR/NAME/cert.pem key.pem permissions.xml permissions.p7s profile.xml
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
template=${CONTIMO_SECURE_PROFILE_TEMPLATE:-$here/../profiles/secure.xml}
[[ $# -ge 1 && $1 != -h && $1 != --help ]] || { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
out=$1; shift
command -v openssl >/dev/null || { echo "make-test-pki: openssl is needed (apt-get install openssl)" >&2; exit 1; }
[[ -f $template ]] || { echo "make-test-pki: profile template $template not found" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
# DDS domain ids the documents cover: every id contimo accepts.
domain_min=0 domain_max=232
# Permissions validity: the documents' own dates (independent of certificate validity).
not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d '+2 years' +%Y-%m-%dT%H:%M:%S)

# Subject names are written once here and used both in the certificate and in the permissions grant, which
# Fast DDS compares with the certificate's subject.
subject_dn() { echo "/C=DE/O=$1/CN=$2"; }          # openssl -subj form
subject_grant() { echo "CN=$2, O=$1, C=DE"; }      # permissions form (RFC 2253 order)

make_cell() {  # DIR ORG: CA, governance
  local dir=$1 org=$2
  mkdir -p "$dir/ca"
  if [[ ! -f $dir/ca/ca.pem ]]; then
    openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca/ca.key" 2>/dev/null
    chmod 600 "$dir/ca/ca.key"
    openssl req -x509 -new -key "$dir/ca/ca.key" -sha256 -days 730 -subj "$(subject_dn "$org" "$org CA")" \
      -out "$dir/ca/ca.pem"
  fi
  # One CA signs identities and documents here; a real cell may use two (identity_ca != permissions_ca).
  cp "$dir/ca/ca.pem" "$dir/identity_ca.pem"
  cp "$dir/ca/ca.pem" "$dir/permissions_ca.pem"
  # openssl ca keeps its bookkeeping here (needed only for the explicit start and end dates of 'expired').
  : >"$dir/ca/index.txt"
  [[ -f $dir/ca/serial ]] || echo 1000 >"$dir/ca/serial"
  cat >"$dir/ca/openssl-ca.cnf" <<EOF
[ca]
default_ca = cell
[cell]
dir = $dir/ca
database = \$dir/index.txt
serial = \$dir/serial
new_certs_dir = \$dir
certificate = \$dir/ca.pem
private_key = \$dir/ca.key
default_md = sha256
policy = anything
unique_subject = no
copy_extensions = none
[anything]
countryName = optional
organizationName = optional
commonName = supplied
EOF
  # Unauthenticated participants are refused; discovery, liveliness and every topic's data and metadata
  # are encrypted (AES-GCM); reads and writes are checked against each participant's permissions.
  cat >"$dir/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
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
  sign "$dir" "$dir/governance.xml" "$dir/governance.p7s"
}

sign() {  # CELLDIR IN OUT: S/MIME signature by the cell's CA (the form Fast DDS's access control reads)
  openssl smime -sign -in "$2" -text -out "$3" -signer "$1/ca/ca.pem" -inkey "$1/ca/ca.key"
}

topics() {  # TAG NAME...
  local tag=$1; shift
  [[ $# -gt 0 ]] || return 0
  printf '        <%s><topics>' "$tag"
  printf '<topic>%s</topic>' "$@"
  printf '</topics></%s>\n' "$tag"
}

# Requests addressed to one daemon travel in its partition "contimo.instance.<id>" (service/README.md, "Several
# daemons as one service"); a criterion without partitions allows only the default one, where unaddressed
# requests go. "*" allows any partition (and, as a pattern, the default one).
instance_requests() {  # ROLE
  local tag
  case "$1" in service) tag=subscribe ;; motion-client) tag=publish ;; *) return 0 ;; esac
  printf '        <%s><topics><topic>contimo_request</topic></topics><partitions><partition>*</partition></partitions></%s>\n' \
    "$tag" "$tag"
}

make_identity() {  # CELLDIR ORG NAME ROLE [expired]
  local cell=$1 org=$2 name=$3 role=$4 when=${5:-} dir=$1/$3
  local -a pub sub
  case "$role" in
    service)       pub=("contimo_reply/*" contimo_status); sub=(contimo_request) ;;  # one reply topic per client
    # A client reads only reply topics named after its own certificate (client ids "<NAME>-..."): the daemon's
    # access control refuses to match another identity's reader on them, so replies stay private by signature.
    motion-client) pub=(contimo_request); sub=("contimo_reply/$name-*" contimo_status) ;;
    observer)      pub=(); sub=(contimo_status) ;;
    *) echo "make-test-pki: unknown role '$role' (service, motion-client, observer)" >&2; exit 2 ;;
  esac
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem" 2>/dev/null
  chmod 600 "$dir/key.pem"
  openssl req -new -key "$dir/key.pem" -subj "$(subject_dn "$org" "$name")" -out "$dir/cert.csr"
  local -a dates=(-days 365)
  [[ $when == expired ]] && dates=(-startdate 20200101000000Z -enddate 20200102000000Z)
  openssl ca -batch -notext -config "$cell/ca/openssl-ca.cnf" "${dates[@]}" -in "$dir/cert.csr" \
    -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"
  cat >"$dir/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name-$role">
      <subject_name>$(subject_grant "$org" "$name")</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>$domain_min</min><max>$domain_max</max></id_range></domains>
$(topics publish "${pub[@]}")
$(topics subscribe "${sub[@]}")
$(instance_requests "$role")
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$cell" "$dir/permissions.xml" "$dir/permissions.p7s"
  # The identity's own profile: the template with the container paths replaced by this cell's paths, and the
  # client id prefix its permissions allow (the client library names its reply topic "<NAME>-...").
  sed -e "s#/etc/contimo/security/identity/#$dir/#g" -e "s#/etc/contimo/security/#$cell/#g" \
      -e "s#<properties>#<properties><property><name>contimo.client_id_prefix</name><value>$name</value></property>#" \
      "$template" >"$dir/profile.xml"
  echo "make-test-pki: $dir ($role${when:+, $when})"
}

org="contimo test cell"
make_cell "$out" "$org"
if [[ $# -eq 0 ]]; then
  make_identity "$out" "$org" contimod service
  make_identity "$out" "$org" client motion-client
  make_identity "$out" "$org" mallory motion-client  # a second client: must not reach the first one's replies
  make_identity "$out" "$org" observer observer
  make_identity "$out" "$org" expired motion-client expired
  # A stranger: the same names, but everything signed by another CA.
  make_cell "$out/other-ca" "other cell"
  make_identity "$out/other-ca" "other cell" client motion-client
else
  for spec in "$@"; do
    [[ $spec == *:* ]] || { echo "make-test-pki: expected NAME:ROLE, got '$spec'" >&2; exit 2; }
    make_identity "$out" "$org" "${spec%%:*}" "${spec#*:}"
  done
fi
