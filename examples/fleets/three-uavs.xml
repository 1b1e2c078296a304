<?xml version="1.0" encoding="UTF-8"?>
<!-- Three UAVs (docs/SIMULATOR.md): for the vehicle-removal and message-loss runs. -->
<Resource_State agent_ID="fleet" send_time="0">
  <RESOURCE agent_id="uav1" status="idle" status_time="0" lat="35.6950" lon="-120.7900"
            alt="100" yaw="0" velocity="20" />
  <RESOURCE agent_id="uav2" status="idle" status_time="0" lat="35.6950" lon="-120.7500"
            alt="100" yaw="0" velocity="20" />
  <RESOURCE agent_id="uav3" status="idle" status_time="0" lat="35.7300" lon="-120.7700"
            alt="120" yaw="180" velocity="22" />
</Resource_State>
