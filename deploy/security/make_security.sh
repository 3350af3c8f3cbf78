#!/usr/bin/env bash
# Makes everything DDS Security needs for one swarm (DDS Security 1.1 with the
# plugins Debian's libddsc0debian ships):
#   ca/                 one EC prime256v1 CA; it signs the identities and the
#                       governance and permissions documents
#   identities/NAME_{cert,key}.pem   one identity per process: simworld,
#                       groundstation, monitor, agent1..agentN, perf (ddsperf)
#   governance.xml/.p7s authentication required, join access control, and
#                       encryption of discovery, liveliness, and the
#                       submessages and data of every topic (whole RTPS
#                       messages: --rtps-protection, below)
#   permissions.xml/.p7s one grant per identity (topics below), default DENY
#   config/NAME.xml     the Cyclone <Security> section for that identity; add
#                       it to CYCLONEDDS_URI after the network configuration:
#                       CYCLONEDDS_URI=file://net.xml,file://OUT/config/agent3.xml
#
# Grants (topic names as in DESIGN.md). The per-UAV topics swarm/*,
# sim/actuators, sim/state and sim/depth live in one partition per UAV
# ("uav3", common/dds topics.hpp); readers of the agents' topics subscribe to
# "uav*", an agent reads sim/state and sim/depth in its own partition only;
# everything else is in the default partition:
#   groundstation  publish gs/mission gs/command; subscribe everything
#   agentN         publish swarm/* sim/actuators in partition uavN only;
#                  subscribe swarm/* (uav*), sim/state sim/depth (uavN),
#                  sim/clock sim/events gs/*
#   simworld       publish sim/clock sim/events; sim/state sim/depth (uav*);
#                  subscribe sim/actuators swarm/heartbeat (uav*), gs/command
#   monitor        subscribe everything, publish nothing (swarm-monitor)
#   perf           everything, any partition, but only on the ddsperf
#                  domain (229)
# This binds an agent's identity to its UAV id: agent 3's credentials can
# create writers of swarm/* only in partition uav3, and every reader drops a
# sample whose uav_id is not its writer's partition's UAV.
#
# RTPS message protection (--rtps-protection, default NONE): discovery,
# liveliness and every topic's submessages (metadata: DATA, HEARTBEAT,
# ACKNACK, GAP) and payloads are encrypted whatever this says; SIGN or
# ENCRYPT also wrap each whole RTPS message. With either of them the
# lockstep swarm stalled at 10 % packet loss (peers' trajectories never
# repaired, 0.16x real time against 0.8x; docs/deployment.md), so the
# default leaves the message wrapper off.
#
# Usage: deploy/security/make_security.sh [--agents N] [--out DIR] [--days D]
#                                         [--rtps-protection NONE|SIGN|ENCRYPT]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
agents=5
out="$here/generated"
days=365
rtps_protection=NONE
while [ $# -gt 0 ]; do
  case "$1" in
    --agents) agents="${2:-}"; shift 2 ;;
    --out) out="${2:-}"; shift 2 ;;
    --days) days="${2:-}"; shift 2 ;;
    --rtps-protection) rtps_protection="${2:-}"; shift 2 ;;
    -h|--help) sed -n '2,42p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "make_security: unknown option '$1'" >&2; exit 2 ;;
  esac
done
if ! [[ "$agents" =~ ^[0-9]+$ ]] || [ "$agents" -lt 1 ] || [ "$agents" -gt 64 ]; then
  echo "make_security: --agents must be 1..64" >&2; exit 2
fi
if ! [[ "$days" =~ ^[0-9]+$ ]] || [ "$days" -lt 1 ]; then
  echo "make_security: --days must be a positive number" >&2; exit 2
fi
case "$rtps_protection" in
  NONE|SIGN|ENCRYPT) ;;
  *) echo "make_security: --rtps-protection must be NONE, SIGN or ENCRYPT (got '$rtps_protection')" >&2; exit 2 ;;
esac
command -v openssl > /dev/null || { echo "make_security: needs openssl" >&2; exit 2; }

# Where Debian puts the plugins (NOTES.md): not on the default library path.
readonly plugin_dir="/usr/lib/x86_64-linux-gnu/libddsc0debian"
for p in auth crypto ac; do
  [ -f "$plugin_dir/libdds_security_$p.so" ] ||
    { echo "make_security: $plugin_dir/libdds_security_$p.so missing (package libddsc0debian)" >&2; exit 2; }
done
# Subject fields of every certificate; the permissions must quote the subject
# exactly as openssl prints it with -nameopt RFC2253 (NOTES.md).
readonly org="Swarm" country="GR"
# Domain ids the swarm may use (the project's range) and the ddsperf domain.
readonly max_domain_id=230
readonly perf_domain_id=229

mkdir -p "$out/ca" "$out/identities" "$out/config"
out="$(cd "$out" && pwd)"
chmod 700 "$out"
ca_key="$out/ca/ca_key.pem"
ca_cert="$out/ca/identity_ca.pem"

openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key" 2> /dev/null
openssl req -x509 -new -key "$ca_key" -sha256 -days "$days" -subj "/C=$country/O=$org/CN=Swarm CA" \
  -out "$ca_cert" 2> /dev/null

identities=(simworld groundstation monitor perf)
for id in $(seq 1 "$agents"); do identities+=("agent$id"); done

for name in "${identities[@]}"; do
  key="$out/identities/${name}_key.pem"
  openssl ecparam -name prime256v1 -genkey -noout -out "$key" 2> /dev/null
  openssl req -new -key "$key" -subj "/C=$country/O=$org/CN=$name" -out "$out/identities/$name.csr" 2> /dev/null
  openssl x509 -req -in "$out/identities/$name.csr" -CA "$ca_cert" -CAkey "$ca_key" -CAcreateserial \
    -sha256 -days "$days" -out "$out/identities/${name}_cert.pem" 2> /dev/null
  rm -f "$out/identities/$name.csr"
done
chmod 600 "$out"/identities/*_key.pem "$ca_key"

# --- governance ---------------------------------------------------------------
cat > "$out/governance.xml" << EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>$max_domain_id</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>$rtps_protection</rtps_protection_kind>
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

# --- permissions ----------------------------------------------------------------
not_before="$(date -u +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"
topics_xml() {  # topics_xml TOPIC... -> <topics> element
  local t s="<topics>"
  for t in "$@"; do s+="<topic>$t</topic>"; done
  echo "$s</topics>"
}
# rule publish|subscribe "TOPICS" [PARTITION]: one publish or subscribe rule;
# without a partition it allows only the default partition.
rule() {
  local -  # the topic lists hold '*' patterns: no pathname expansion here
  set -f
  local partitions=""
  [ -n "${3:-}" ] && partitions="<partitions><partition>$3</partition></partitions>"
  # shellcheck disable=SC2086  # topic lists are word lists on purpose
  echo "        <$1>$(topics_xml $2)$partitions</$1>"
}
# grant NAME [DOMAIN] < RULES: one grant, default DENY, with the rules read
# from standard input (lines from rule()).
grant() {
  local name="$1" domains="<id_range><min>0</min><max>$max_domain_id</max></id_range>"
  [ -n "${2:-}" ] && domains="<id>$2</id>"
  local subject
  subject="$(openssl x509 -noout -subject -nameopt RFC2253 -in "$out/identities/${name}_cert.pem" | sed 's/^subject=//')"
  echo "    <grant name=\"${name}_grant\">"
  echo "      <subject_name>$subject</subject_name>"
  echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
  echo "      <allow_rule>"
  echo "        <domains>$domains</domains>"
  cat
  echo "      </allow_rule>"
  echo "      <default>DENY</default>"
  echo "    </grant>"
}
all_uavs="uav*"  # the readers' partition of the per-UAV topics
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
  echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170801/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  grant groundstation < <(rule publish "gs/mission gs/command"; rule subscribe "*"
                          rule subscribe "swarm/* sim/*" "$all_uavs")
  grant simworld < <(rule publish "sim/clock sim/events"
                     rule publish "sim/state sim/depth" "$all_uavs"
                     rule subscribe "gs/command"
                     rule subscribe "sim/actuators swarm/heartbeat" "$all_uavs")
  grant monitor < <(rule subscribe "*"; rule subscribe "swarm/* sim/*" "$all_uavs")
  # ddsperf uses a partition of its own.
  grant perf "$perf_domain_id" < <(rule publish "*" "*"; rule subscribe "*" "*")
  for id in $(seq 1 "$agents"); do
    grant "agent$id" < <(rule publish "swarm/* sim/actuators" "uav$id"
                         rule subscribe "sim/clock sim/events gs/*"
                         rule subscribe "sim/state sim/depth" "uav$id"
                         rule subscribe "swarm/*" "$all_uavs")
  done
  echo '  </permissions>'
  echo '</dds>'
} > "$out/permissions.xml"

for doc in governance permissions; do
  openssl smime -sign -in "$out/$doc.xml" -text -out "$out/$doc.p7s" -signer "$ca_cert" -inkey "$ca_key"
done

# --- one Cyclone <Security> section per identity ------------------------------------
for name in "${identities[@]}"; do
  cat > "$out/config/$name.xml" << EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security for identity '$name' (made by deploy/security/make_security.sh).
     Append to CYCLONEDDS_URI after the network configuration. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Security>
      <Authentication>
        <Library path="$plugin_dir/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$ca_cert</IdentityCA>
        <IdentityCertificate>file:$out/identities/${name}_cert.pem</IdentityCertificate>
        <PrivateKey>file:$out/identities/${name}_key.pem</PrivateKey>
      </Authentication>
      <Cryptographic>
        <Library path="$plugin_dir/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
      <AccessControl>
        <Library path="$plugin_dir/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$ca_cert</PermissionsCA>
        <Governance>file:$out/governance.p7s</Governance>
        <Permissions>file:$out/permissions.p7s</Permissions>
      </AccessControl>
    </Security>
  </Domain>
</CycloneDDS>
EOF
done
echo "$agents" > "$out/agents"
echo "make_security: CA, ${#identities[@]} identities, signed governance and permissions in $out"
