<?xml version="1.0" encoding="UTF-8"?>
<!-- One UAV (docs/SIMULATOR.md), south-west of the paper's areas, heading north. -->
<Resource_State agent_ID="fleet" send_time="0">
  <RESOURCE agent_id="uav1" status="idle" status_time="0" lat="35.7050" lon="-120.7850"
            alt="100" yaw="0" velocity="20" />
</Resource_State>
