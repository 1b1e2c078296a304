<MCL>
  <MISSION mid="loiter"><TRACK DIMENSION="0" REFERENCE="INERTIAL" RADIUS="0"><POINT LAT="1" LON="1" /></TRACK></MISSION>
  <MISSION mid="sweep"><TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="-30">
    <POINT LAT="0" LON="0" /><POINT LAT="0" LON="0.01" /><POINT LAT="0.01" LON="0.01" />
  </TRAVEL></MISSION>
  <TRANSITION id="t" />
  <IARC id="a" mission="loiter" transition="t"><CONDITION timer="0" /></IARC>
</MCL>
