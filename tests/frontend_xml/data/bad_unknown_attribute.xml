<MCL>
  <MISSION mid="m" colour="red">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
      <POINT LAT="1" LON="2"/>
    </TRAVEL>
  </MISSION>
</MCL>
