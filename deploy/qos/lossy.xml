<?xml version="1.0" encoding="UTF-8"?>
<!--
  ATC-DODA QoS profile "lossy": 20% of radar updates lost (tracks coast up to 5 updates) and every report one update (12 s) late; every packet stays on this host.
  Loaded by every process (supervisor, airspace_sim, aircraft_agent) through
  the option qos FILE or the environment variable ATC_QOS_PROFILE. Every topic's QoS is
  documented in deploy/qos/README.md. Generated from profile_template.xml.in
  by make_profiles.sh; edit the template, not this file.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- One host: UDP on 127.0.0.1 only. The built-in transports are off (they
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
         (idl/wire/discovery.h). -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>atc_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>2</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="atc_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>atc_loopback</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <!-- A vanished participant is dropped after 10 s. With 4 s,
                 200 agents starting at once on 2 cores starved processes
                 long enough for airspace_sim to drop 6 live ones. -->
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <mutation_tries>0</mutation_tries>
        </builtin>
        <port>
          <portBase>7400</portBase>
          <domainIDGain>250</domainIDGain>
          <participantIDGain>2</participantIDGain>
        </port>
        <allocation>
          <send_buffers>
            <preallocated_number>1</preallocated_number>
            <dynamic>true</dynamic>
          </send_buffers>
        </allocation>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- Every writer heartbeats every 100 ms (Fast DDS default: 3 s) unless
         said otherwise below: a lost packet of a reliable topic is resent
         within a tenth of a second, which lockstep needs under packet loss. -->

    <!-- atc/radar_sweep: a step's radar updates of every aircraft, one
         sample a step (sim -> agents); it is also the agents' clock (the
         run's last sweep says it ended). Reliable (lockstep needs every
         sweep). Transient-local, last 8: a late or replacement agent
         receives the recent sweeps at once and rebuilds the same traffic
         picture (delay + coast <= 7 updates). The reader keeps all: a
         foreign writer flooding the topic must not push the simulator's
         sweep out before the agent takes it (the agent then drops samples of
         other processes).
         No heartbeat piggybacked on its data: Fast DDS 2.9 adds one
         addressed to every matched reader after each DATA it sends once its
         history is full (KEEP_LAST 8: from the 8th step on), even a DATA to
         one late joiner, and every reader must answer it with an ACKNACK.
         With N agents that made ~10 heartbeats to all per new agent (its
         transient-local history), N^2 datagrams a wave of arrivals: at 200
         agents, 29 heartbeats a step reached each agent. Without them a
         reader acknowledges on the periodic heartbeat (100 ms), which also
         tells it of a lost sweep, as before.
         airspace_sim sets this writer's heartbeat period in code, from the
         run's aircraft (wire::sweep_heartbeat_period_s, idl/wire/lockstep.h):
         10 ms up to 50 aircraft, growing to 100 ms at 200; the 100 ms here
         is what any other writer of the topic gets. -->
    <data_writer profile_name="radar_sweep_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <!-- Room for 8 sweeps made when the reader is (Fast DDS's default is
         100, each as big as its sizing of a sweep): a transient-local
         history is 8, and the history grows past it if ever needed. It
         halved the reader's creation (4.6 -> 2.2 ms of CPU) in every
         agent's start. -->
    <data_reader profile_name="radar_sweep_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <!-- The surveillance error model the agents see the traffic through
           (airspace_sim/surveillance/surveillance_model.h). -->
      <propertiesPolicy>
        <properties>
          <property><name>atc.surveillance.position_sigma_m</name><value>0</value></property>
          <property><name>atc.surveillance.speed_sigma_mps</name><value>0</value></property>
          <property><name>atc.surveillance.loss_probability</name><value>0.2</value></property>
          <property><name>atc.surveillance.delay_updates</name><value>1</value></property>
          <property><name>atc.surveillance.max_coast_updates</name><value>5</value></property>
          <property><name>atc.surveillance.seed</name><value>2</value></property>
        </properties>
      </propertiesPolicy>
    </data_reader>

    <!-- atc/aircraft_state: the same radar updates, one instance per
         aircraft, for observers (a display, a recorder); the agents read the
         sweeps. Reliable, transient-local, last 1 per aircraft: a joining
         observer gets every aircraft's latest report. The simulator
         unregisters an aircraft's instance when it leaves the sector.
         Unlimited instances: the default of 10 would silently drop the 11th
         aircraft. -->
    <data_writer profile_name="aircraft_state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="aircraft_state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/sim_clock: one sample per step, single instance, for the
         supervisor and observers (agents take the sweep as their clock);
         transient-local so a joining reader learns the current step at once. -->
    <data_writer profile_name="sim_clock_writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="sim_clock_reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/speed_advisory: an agent's answer, one instance per aircraft.
         Reliable, depth 1, transient-local: an advisory written before the
         simulator's reader matched this writer (discovery is per endpoint
         pair) is still delivered on the match; old steps are rejected by
         their step number.
         Automatic liveliness with a 2 s lease: a killed agent's writer is
         declared not alive within 2 s. The deadline (real-time mode) is set
         by the processes from the time scale: decision interval / scale. -->
    <data_writer profile_name="speed_advisory_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="speed_advisory_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/separation_event and atc/aircraft_lifecycle: what the supervisor
         logs and scores. Reliable, keep-all: no event may be lost. Lifecycle
         is transient-local so a (re)started reader gets the events so far.
         Heartbeat every 10 ms: a simulation ends only when the supervisor has
         acknowledged every event, and a reader acknowledges on a heartbeat;
         at 100 ms that wait took ~95 ms of every simulation. A writer
         heartbeats only while a sample is unacknowledged: about once an
         event. -->
    <data_writer profile_name="separation_event_writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="separation_event_reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="aircraft_lifecycle_writer">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="aircraft_lifecycle_reader">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/agent_roster: which agent process (pid, incarnation) answers for
         each aircraft, from the supervisor. Reliable, transient-local, last
         entry per aircraft. -->
    <data_writer profile_name="agent_roster_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="agent_roster_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/host_announce: a launcher's presence and load, every second.
         Reliable, volatile (only the present matters), last one per host;
         automatic liveliness with a 3 s lease. The supervisor judges a host
         lost by the age of its last announcement (its host timeout). -->
    <data_writer profile_name="host_announce_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>3</sec></lease_duration>
          <announcement_period><sec>1</sec></announcement_period>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="host_announce_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>3</sec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/launch_request: supervisor -> launchers, keyed by (host,
         process). Reliable and transient-local: a request written before
         the launcher's reader matched is delivered when it does (a launcher
         that restarts ignores requests for its earlier start). Last 4 per
         key (start, signals, release); the reader keeps all. Automatic
         liveliness, 3 s lease: a launcher whose supervisor is gone (no live
         writer) stops what it started for it. -->
    <data_writer profile_name="launch_request_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>3</sec></lease_duration>
          <announcement_period><sec>1</sec></announcement_period>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="launch_request_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>3</sec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- atc/launch_status: launchers -> supervisor, keyed like the requests:
         started (pid), ended (exit status), refused (reason). -->
    <data_writer profile_name="launch_status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="launch_status_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
