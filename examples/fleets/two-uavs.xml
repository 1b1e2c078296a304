<?xml version="1.0" encoding="UTF-8"?>
<!-- Two UAVs for the paper's examples (docs/SIMULATOR.md): a Resource_State document,
     one RESOURCE per vehicle: agent_id, lat, lon, alt (metres), yaw (degrees clockwise
     from north), velocity (m/s, default 20; the turn radius follows from it: 100 m at
     20 m/s). both start south-west of the border, heading east. -->
<Resource_State agent_ID="fleet" send_time="0">
  <RESOURCE agent_id="uav1" status="idle" status_time="0" lat="35.6970" lon="-120.7950"
            alt="100" yaw="90" velocity="20" />
  <RESOURCE agent_id="uav2" status="idle" status_time="0" lat="35.6920" lon="-120.7950"
            alt="120" yaw="90" velocity="20" />
</Resource_State>
