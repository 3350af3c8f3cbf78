# The swarm as containers: simworld, groundstation and 5 agents on one
# internal bridge network (no route out of it) with its own subnet, DDS pinned
# to that network (deploy/cyclonedds/compose.xml, in the image), the scenario
# mounted from the host, the run directory (logs, truth log, report.md) a
# volume on the host. Build the image first (docker/README.md), then from the
# repo root:
#   docker compose -f deploy/docker-compose.yml up --abort-on-container-exit
#   podman-compose -f deploy/docker-compose.yml up --abort-on-container-exit
# The mission ends when the ground station exits (report written); with
# --abort-on-container-exit that stops the others, as deploy/launch_local.sh
# does. Variables (defaults in brackets): SWARM_IMAGE [localhost/uav-swarm:latest],
# SWARM_CONFIG_DIR [../config], SWARM_SCENARIO_FILE [scenarios/default.yaml],
# SWARM_RUN_DIR [../runs/compose], SWARM_DOMAIN_ID [0].
x-swarm-node: &node
  image: ${SWARM_IMAGE:-localhost/uav-swarm:latest}
  volumes:
    - ${SWARM_CONFIG_DIR:-../config}:/scenario:ro
    - ${SWARM_RUN_DIR:-../runs/compose}:/run/swarm
  networks:
    - swarmnet
  healthcheck:
    test: ["CMD", "/opt/swarm/healthcheck.sh"]
    interval: 10s
    timeout: 8s
    retries: 3
    start_period: 20s

services:
  simworld:
    <<: *node
    hostname: simworld
    environment:
      SWARM_ROLE: simworld
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml
  groundstation:
    <<: *node
    hostname: groundstation
    environment:
      SWARM_ROLE: groundstation
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml
  agent1:
    <<: *node
    hostname: agent1
    environment:
      SWARM_ROLE: agent
      SWARM_UAV_ID: "1"
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml
  agent2:
    <<: *node
    hostname: agent2
    environment:
      SWARM_ROLE: agent
      SWARM_UAV_ID: "2"
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml
  agent3:
    <<: *node
    hostname: agent3
    environment:
      SWARM_ROLE: agent
      SWARM_UAV_ID: "3"
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml
  agent4:
    <<: *node
    hostname: agent4
    environment:
      SWARM_ROLE: agent
      SWARM_UAV_ID: "4"
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml
  agent5:
    <<: *node
    hostname: agent5
    environment:
      SWARM_ROLE: agent
      SWARM_UAV_ID: "5"
      SWARM_AGENTS: "5"
      SWARM_SCENARIO: /scenario/${SWARM_SCENARIO_FILE:-scenarios/default.yaml}
      SWARM_DOMAIN_ID: "${SWARM_DOMAIN_ID:-0}"
      CYCLONEDDS_URI: file:///opt/swarm/cyclonedds/compose.xml

networks:
  swarmnet:
    driver: bridge
    internal: true   # DDS stays on this network: no route to the host's interfaces
    ipam:
      config:
        - subnet: 10.232.0.0/24   # a dedicated test subnet (DESIGN.md, local networking rule)
