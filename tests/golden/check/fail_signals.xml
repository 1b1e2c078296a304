<?xml version="1.0" encoding="UTF-8"?>
<!-- What the checker refuses about signals. -->
<MCL>
  <TRANSITION id="t"/>
  <IARC id="a" mission="M" transition="t">
    <CONDITION onStatus="done"/>
    <ACTION remove="one" clear="true"/>
  </IARC>
  <IARC id="b" mission="M" transition="t">
    <CONDITION signal="not a name"/>
  </IARC>
  <MISSION mid="M">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL>
  </MISSION>
  <MISSION mid="L">
    <TRACK DIMENSION="0" REFERENCE="INERTIAL" SIGNAL="s"><POINT LAT="35.7" LON="-120.7"/></TRACK>
  </MISSION>
</MCL>
