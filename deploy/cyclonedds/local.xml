<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for local runs and tests: everything stays on the
  loopback interface (DESIGN.md, "Local networking rule"). Multicast is enabled
  on lo so that SPDP discovery works without a peer list. The participant
  index goes up to 120 so that a 25-UAV swarm plus tools fits on one host.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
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
