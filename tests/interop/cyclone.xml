<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for a run on one host (deploy/qos/README.md, "Another DDS"):
     the loopback interface, and discovery unicast to the standard ports of
     participants 0 and 1 there (supervisor and airspace_sim), because the
     one-host profiles send no multicast. The port mapping is Cyclone's
     default, the RTPS standard one. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <!-- Ports of its own choosing, announced in its discovery data: the
           standard ids' ports belong to the run's participants. It
           announces itself to the peer's ids below MaxAutoParticipantIndex
           (0 and 1), every second: the run's participants do not know its
           ports, so until its next announcement they cannot answer. -->
      <ParticipantIndex>none</ParticipantIndex>
      <MaxAutoParticipantIndex>2</MaxAutoParticipantIndex>
      <SPDPInterval>1s</SPDPInterval>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
