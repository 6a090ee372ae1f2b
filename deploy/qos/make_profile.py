#!/usr/bin/env python3
"""Writes one QoS profile file from profile_template.xml.in.

Every profile has the same topics; two things vary:
  --surveillance clean|noisy|lossy   the sweep reader's error model
  --transport loopback|lan           where packets go
For a LAN (one file per host), the interface is always named, never "all":
  --interface IP                     this host's address (the only one used)
  --discovery multicast              SPDP multicast on that interface
  --discovery peers:IP,IP,...        unicast to the listed hosts (no multicast)
  --discovery server:IP:PORT         Fast DDS discovery server (fast-discovery-server -i 0)
The discovery server's own file (UDP on its address only, no shared memory,
which it would otherwise offer to clients on its host that have none):
  make_profile.py --server 10.201.0.1:11811 --out server.xml
  fast-discovery-server -x server.xml

  make_profile.py --name lan --surveillance clean --transport lan \\
      --interface 10.201.0.1 --discovery peers:10.201.0.1,10.201.0.2 --out lan.xml
"""
import argparse
import ipaddress
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

SURVEILLANCE = {
    "clean": ("perfect surveillance",
              dict(position_sigma_m=0, speed_sigma_mps=0, loss_probability=0, delay_updates=0, max_coast_updates=5, seed=0)),
    "noisy": ("radar-like measurement errors: 500 m position and 2.5 m/s speed (1 sigma)",
              dict(position_sigma_m=500, speed_sigma_mps=2.5, loss_probability=0, delay_updates=0, max_coast_updates=5, seed=1)),
    "lossy": ("20% of radar updates lost (tracks coast up to 5 updates) and every report one update (12 s) late",
              dict(position_sigma_m=0, speed_sigma_mps=0, loss_probability=0.2, delay_updates=1, max_coast_updates=5, seed=2)),
}

# Fast DDS's default GUID prefix of discovery server 0 (fast-discovery-server -i 0).
SERVER0_PREFIX = "44.53.00.5f.45.50.52.4f.53.49.4d.41"

# The RTPS standard port mapping, what every DDS implementation uses by
# default. The processes set it again in code (idl/wire/port_mapping.h),
# and take domain gain 500 (wide) or 1250 (vast) instead when a run has
# more than 120 (245) participants on one host.
PORTS = """        <port>
          <portBase>7400</portBase>
          <domainIDGain>250</domainIDGain>
          <participantIDGain>2</participantIDGain>
        </port>"""

# One send buffer made at the start; more only while threads send at once
# (dynamic). Fast DDS's default makes 2 + one per receiving thread, each
# twice the UDP message size and zero-filled: 512 KB and ~100 page faults
# in every new agent, which sends datagrams of a few hundred bytes.
SEND_BUFFERS = """        <allocation>
          <send_buffers>
            <preallocated_number>1</preallocated_number>
            <dynamic>true</dynamic>
          </send_buffers>
        </allocation>"""

# No mutation_tries: Fast DDS would move a participant whose ports are
# taken to the next id's ports, and create it without any port (found by
# no one) when the tries run out. The processes choose their ids instead
# (idl/wire/node.h): the supervisor 0, airspace_sim 1, an agent the first id
# from its aircraft id whose ports are free, inside the domain's 2..119
# (2..244 with the wide mapping, 2..619 with the vast one).
MUTATIONS = """          <mutation_tries>0</mutation_tries>"""

LEASE = """            <!-- A vanished participant is dropped after 10 s. With 4 s,
                 200 agents starting at once on 2 cores starved processes
                 long enough for airspace_sim to drop 6 live ones. -->
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>"""


def locator(ip, port=None):
    p = f"<port>{port}</port>" if port is not None else ""
    return f"<locator><udpv4><address>{ip}</address>{p}</udpv4></locator>"


# Socket buffers of 4 MB (the kernel caps them at net.core.rmem_max /
# wmem_max): a step's burst of states and acknowledgements to and from 50
# agents overflowed the 208 KB default (5-9 thousand drops a run) and every
# dropped datagram waited for a heartbeat to be resent.
BUFFERS = """        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>"""


def participant(transport_id, whitelist_ip, peers_range, discovery, lists, comment, properties=""):
    peers = f"\n        <maxInitialPeersRange>{peers_range}</maxInitialPeersRange>" if peers_range else ""
    return f"""    <!-- {comment} -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>{transport_id}</transport_id>
        <type>UDPv4</type>
{BUFFERS}
        <interfaceWhiteList><address>{whitelist_ip}</address></interfaceWhiteList>{peers}
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="atc_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>{transport_id}</transport_id></userTransports>
        <builtin>
          <discovery_config>
{discovery}{LEASE}
          </discovery_config>
{lists}
{MUTATIONS}
        </builtin>
{PORTS}
{SEND_BUFFERS}
{"        <defaultUnicastLocatorList>" + chr(10) + "          " + locator(whitelist_ip) + chr(10) + "        </defaultUnicastLocatorList>"}{properties}
      </rtps>
    </participant>"""


def loopback():
    lists = f"""          <initialPeersList>
            {locator("127.0.0.1")}
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            {locator("127.0.0.1")}
          </metatrafficUnicastLocatorList>"""
    comment = """One host: UDP on 127.0.0.1 only. The built-in transports are off (they
         would add shared memory and every network card) and no multicast is
         sent. Discovery is unicast to the loopback ports of participants 0
         and 1 only: the supervisor and airspace_sim take those ids
         (idl/wire/node.h), every other process the first free id from 2. An
         agent thus announces itself to the two processes it talks to, they
         answer, and agents never discover one another: discovery grows as N,
         not N^2 (with 245 peers a 100-agent run was still short of step 82
         after 2 minutes at load average 110; with two, 30 s).
         The ports are the RTPS standard ones (7400 + 250 d ...): room for
         120 participants a host, and a third-party DDS tool hears the run
         with its defaults. A run with more participants on one host takes
         domain gain 500 (245 participants, domains 0..115) or 1250 (620,
         domains 0..45: steady:500), chosen by the supervisor
         (idl/wire/port_mapping.h); such a run also finds its participants
         through the supervisor as discovery server, not this list
         (idl/wire/discovery.h)."""
    return participant("atc_loopback", "127.0.0.1", 2, "", lists, comment), "every packet stays on this host"


def ip(text, what):
    try:
        return str(ipaddress.IPv4Address(text))
    except ValueError:
        sys.exit(f"make_profile.py: {what}: '{text}' is not an IPv4 address")


def lan(interface, discovery):
    interface = ip(interface, "--interface")
    unicast = f"""          <metatrafficUnicastLocatorList>
            {locator(interface)}
          </metatrafficUnicastLocatorList>"""
    if discovery == "multicast":
        lists = unicast + f"""
          <metatrafficMulticastLocatorList>
            {locator("239.255.0.1")}
          </metatrafficMulticastLocatorList>"""
        return (participant("atc_lan", interface, 245, "", lists,
                            f"LAN: UDP on {interface} only; discovery by SPDP multicast (239.255.0.1) on that interface."),
                f"UDP on {interface} only, multicast discovery")
    if discovery.startswith("peers:"):
        peers = [ip(p, "--discovery peers") for p in discovery[len("peers:"):].split(",") if p]
        if not peers:
            sys.exit("make_profile.py: --discovery peers: give at least one IP (peers:IP,IP,...)")
        lists = "          <initialPeersList>\n" + "".join(f"            {locator(p)}\n" for p in peers) + \
            "          </initialPeersList>\n" + unicast
        return (participant("atc_lan", interface, 245, "", lists,
                            f"LAN: UDP on {interface} only; discovery unicast to the first 245 participants of each of "
                            f"{', '.join(peers)}; no multicast is sent."),
                f"UDP on {interface} only, discovery by initial peers {','.join(peers)}")
    if discovery.startswith("server:"):
        addr, _, port = discovery[len("server:"):].rpartition(":")
        addr = ip(addr, "--discovery server")
        if not port.isdigit() or not 0 < int(port) < 65536:
            sys.exit(f"make_profile.py: --discovery server: '{port}' is not a port (server:IP:PORT)")
        disc = f"""            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="{SERVER0_PREFIX}">
                <metatrafficUnicastLocatorList>
                  {locator(addr, int(port))}
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
"""
        return (participant("atc_lan", interface, 245, disc, unicast,
                            f"LAN: UDP on {interface} only; discovery through the server {addr}:{port} "
                            f"(fast-discovery-server -i 0); no multicast is sent."),
                f"UDP on {interface} only, discovery server {addr}:{port}")
    sys.exit(f"make_profile.py: --discovery: '{discovery}' is not multicast, peers:IP,... or server:IP:PORT")


def server_profile(addr_port, out):
    addr, _, port = addr_port.rpartition(":")
    addr = ip(addr, "--server")
    if not port.isdigit() or not 0 < int(port) < 65536:
        sys.exit(f"make_profile.py: --server: '{port}' is not a port (IP:PORT)")
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Discovery server 0 of an ATC-DODA LAN: UDP on {addr} only, listening on
     port {port}. Generated by make_profile.py --server; run it with
     fast-discovery-server -x THIS_FILE. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_lan</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>{addr}</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="atc_discovery_server" is_default_profile="true">
      <rtps>
        <prefix>{SERVER0_PREFIX}</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>atc_lan</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            {locator(addr, int(port))}
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
"""
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--server", metavar="IP:PORT", help="write the discovery server's own profile instead")
    ap.add_argument("--name")
    ap.add_argument("--surveillance", choices=sorted(SURVEILLANCE), default="clean")
    ap.add_argument("--transport", choices=["loopback", "lan"], default="loopback")
    ap.add_argument("--interface", help="LAN: this host's IPv4 address")
    ap.add_argument("--discovery", help="LAN: multicast | peers:IP,... | server:IP:PORT")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.server:
        server_profile(a.server, a.out)
        return
    if not a.name:
        sys.exit("make_profile.py: --name is required")
    if a.transport == "lan":
        if not a.interface or not a.discovery:
            sys.exit("make_profile.py: --transport lan needs --interface IP and --discovery")
        part, where = lan(a.interface, a.discovery)
    else:
        if a.interface or a.discovery:
            sys.exit("make_profile.py: --interface and --discovery are for --transport lan")
        part, where = loopback()
    summary, props = SURVEILLANCE[a.surveillance]
    prop_xml = "\n".join(f"          <property><name>atc.surveillance.{k}</name><value>{v}</value></property>"
                         for k, v in props.items())
    with open(os.path.join(HERE, "profile_template.xml.in")) as f:
        t = f.read()
    t = (t.replace("@NAME@", a.name).replace("@SUMMARY@", f"{summary}; {where}.")
         .replace("@SURVEILLANCE@", prop_xml).replace("@PARTICIPANT@", part))
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(t)
    os.replace(tmp, a.out)  # never a half-written profile


if __name__ == "__main__":
    main()
