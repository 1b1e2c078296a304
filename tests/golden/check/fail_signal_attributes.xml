<?xml version="1.0" encoding="UTF-8"?>
<!-- What the reader refuses about signal attributes. -->
<MCL>
  <TRANSITION id="t"/>
  <IARC id="c" mission="M" transition="t">
    <CONDITION signal="s" timer="5"/>
  </IARC>
  <IARC id="d" mission="M" transition="t">
    <CONDITION signal="s"/>
    <ACTION clear="maybe"/>
  </IARC>
  <MISSION mid="M">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL"/>
  </MISSION>
</MCL>
