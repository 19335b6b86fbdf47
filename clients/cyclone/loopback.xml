<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS configuration of contimo-cyclone: the counterpart of deploy/profiles/loopback.xml. UDP on
     127.0.0.1 only, no multicast (nothing leaves the machine), so discovery is unicast: this participant sends its
     announcements to the participant indexes 0..31 on 127.0.0.1 (the ports contimod and the Fast DDS clients
     listen on, 7410 + 250 * domain + 2 * index), and contimod's initial-peer announcements reach this one at the
     index it takes (auto: the first free port). contimo-cyclone uses this file unless CYCLONEDDS_URI is set. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
