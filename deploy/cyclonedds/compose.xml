<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for the compose swarm (deploy/docker-compose.yml)
  and any container of docker/Dockerfile: pinned to the container's eth0,
  i.e. the compose bridge network (10.232.0.0/24, internal), with multicast
  discovery on that network only. The participant index goes up to 120 as in
  local.xml. For lossy networks see tests/net/cyclonedds-netns.xml.in (its
  heartbeat and message-size settings, and why).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
