<?xml version="1.0" encoding="UTF-8"?>
<!-- CycloneDDS for every CSL process on one machine (docs/DDS.md): the loopback interface
     only, no multicast, discovery by unicast to 127.0.0.1, and room for 32 processes per
     domain (the 0.10 default of 9 makes the 10th process fail). The programs use this
     file unless given --dds-config FILE or CYCLONEDDS_URI is set. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
