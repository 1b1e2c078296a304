<MCL>
  <MISSION mid="1"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7" /></TRAVEL></MISSION>
  <TRANSITION id="t" />
  <IARC id="a" mission="1" transition="t"><CONDITION onStatus="finished" /><ACTION remove="some" /></IARC>
</MCL>
