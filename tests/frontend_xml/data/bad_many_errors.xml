<MCL>
  <MISSION>
    <TRAVEL DIMENSION="3" REFERENCE="GPS">
      <POINT LAT="north" LON="2"/>
    </TRAVEL>
  </MISSION>
  <IARC id="a" mission="m" transition="t">
    <CONDITION onStatus="done" timer="5"/>
    <ACTION remove="some"/>
  </IARC>
  <OARC id="o" transition="t"/>
  <WAYPOINT id="w"/>
  <DELETE_ACTION id="x"/>
</MCL>
