<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for local runs and tests: everything stays on the
  loopback interface (DESIGN.md, "Local networking rule"). Multicast is enabled
  on lo so that SPDP discovery works without a peer list. The participant
  index goes up to 120 so that a 25-UAV swarm plus tools fits on one host.

  Loopback has a 64 KiB MTU: messages up to 60000 bytes with fragments of
  58000 carry a 38 KB depth frame in one datagram instead of 29 (Cyclone's
  defaults of 14720 and 1344 bytes are sized for Ethernet). One receive
  thread serves all sockets, so a tick's state and clock wake one thread
  instead of two. Reliable writers send their periodic heartbeats every
  500 ms instead of every 100 ms: each heartbeat draws an ACKNACK from
  every reader, and on loopback a sample is lost only to a full socket
  buffer; such a sample waits up to 0.5 s for its repair, which the
  lockstep's failure rule (answer timeout with DDS liveliness lost) does
  not take for a failure.
  All three cut the lockstep's CPU per tick (docs/performance.md, "Cyclone
  configuration for loopback").
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <DontRoute>true</DontRoute>
      <MaxMessageSize>60000B</MaxMessageSize>
      <FragmentSize>58000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
    <Internal>
      <MultipleReceiveThreads>false</MultipleReceiveThreads>
      <HeartbeatInterval>500ms</HeartbeatInterval>
    </Internal>
  </Domain>
</CycloneDDS>
