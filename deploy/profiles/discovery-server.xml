<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS Discovery Server profile, for networks without multicast (README.md, "Discovery without
     multicast"). Participants announce themselves neither by multicast nor to initial peers: each registers
     with the discovery server, started with its own profile:
       fast-discovery-server -x fast-discovery-server.xml          (Debian: fastdds-tools)
     which passes on what the others need. Once discovered, participants talk to each other directly (unicast
     UDP); the server only brokers discovery.

     As shipped it works on one machine (the server and every participant on 127.0.0.1). On a network, per host:
       - the interfaceWhiteList address: this host's address;
       - the RemoteServer locator address: the server's address (the same on every host).
     The prefix is server id 0's (fast-discovery-server.xml; `-i 0` gives the same).

     SUPER_CLIENT, not CLIENT: contimod creates its writer on a client's reply topic when it discovers that
     client's reader, a topic it has no endpoint on until then, and a CLIENT is told only of endpoints that match
     its own (a daemon with CLIENT answered no ping; service/FAST-DDS-NOTES.md, "Discovery Server"). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>contimo_udp_host</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="contimo_discovery_server" is_default_profile="true">
      <rtps>
        <name>contimo</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>contimo_udp_host</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- As the loopback profile: a killed participant is dropped within 5 s. -->
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
