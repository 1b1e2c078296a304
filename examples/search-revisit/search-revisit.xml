<?xml version="1.0" encoding="UTF-8"?>
<!-- The search-and-revisit scenario (examples/search-revisit/README.md): search-revisit.csl in XML. -->
<MCL>
  <TRANSITION id="seen"/>
  <IARC id="a" mission="Search" transition="seen">
    <CONDITION signal="truck_seen"/>
    <ACTION remove="one" clear="true"/>
  </IARC>
  <OARC id="o" transition="seen" mission="Look"/>
  <MISSION mid="Search" name="Search the area">
    <TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="100">
      <POINT LAT="35.705" LON="-120.785"/>
      <POINT LAT="35.705" LON="-120.775"/>
      <POINT LAT="35.712" LON="-120.775"/>
      <POINT LAT="35.712" LON="-120.785"/>
    </TRAVEL>
  </MISSION>
  <MISSION mid="Look" name="Look at the truck">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL" SIGNAL="truck_seen"/>
  </MISSION>
  <TOKEN mid="Search" id="1"/>
</MCL>
