<?xml version="1.0" encoding="UTF-8"?>
<!-- Signals (docs/SEMANTICS.md section 10) in XML: the same controller as ok_signals.csl. -->
<MCL>
  <TRANSITION id="seen"/>
  <IARC id="a" mission="Search" transition="seen">
    <CONDITION signal="truck_seen"/>
    <ACTION remove="one" clear="true"/>
  </IARC>
  <IARC id="b" mission="Search" transition="seen">
    <CONDITION signal="truck_seen"/>
    <ACTION remove="all"/>
  </IARC>
  <OARC id="o" transition="seen" mission="Look"/>
  <MISSION mid="Search">
    <TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="100">
      <POINT LAT="35.705" LON="-120.785"/>
      <POINT LAT="35.705" LON="-120.775"/>
      <POINT LAT="35.712" LON="-120.775"/>
    </TRAVEL>
  </MISSION>
  <MISSION mid="Look" name="Look">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL" RADIUS="50" SIGNAL="truck_seen"/>
  </MISSION>
  <MISSION mid="Hold">
    <TRACK DIMENSION="0" REFERENCE="INERTIAL" SIGNAL="other"/>
  </MISSION>
  <TOKEN mid="Search" id="1"/>
</MCL>
