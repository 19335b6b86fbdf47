<?xml version="1.0" encoding="UTF-8" ?>
<!-- The Fast DDS Discovery Server for discovery-server.xml (README.md, "Discovery without multicast"):
       fast-discovery-server -x fast-discovery-server.xml
     As shipped it listens on 127.0.0.1:11811 (one machine). On a network: both addresses below, the server
     host's address. Server id 0: the prefix discovery-server.xml names.

     Why a profile and not `fast-discovery-server -i 0 -l ADDRESS`: that server keeps its builtin transports
     (every interface, shared memory), and a contimo participant on the server's own host, whose UDPv4
     transport is limited to the host's address, never hears from it: `contimo ping` there timed out while
     the same ping from another host was answered (service/FAST-DDS-NOTES.md, "Discovery Server"). Limited to
     the host's address as the participants are, the server serves its own host too. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>contimo_udp_host</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="contimo_discovery_server_0" is_default_profile="true">
      <rtps>
        <name>contimo discovery server</name>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>contimo_udp_host</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
