<!-- "did you mean" only for a near miss (docs/SYNTAX.md, "Checker messages"). -->
<MCL>
  <MISSION mid="1"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="1" LON="1" /></TRAVEL></MISSION>
  <MISSION mid="patrol"><TRACK DIMENSION="1" REFERENCE="INERTIAL"><POINT LAT="1" LON="1" /><POINT LAT="2" LON="2" /></TRACK></MISSION>
  <TRANSITION id="T21" />
  <IARC id="a" mission="4" transition="T21"><CONDITION onStatus="done" /></IARC>
  <IARC id="b" mission="patroll" transition="T21"><CONDITION onStatus="done" /></IARC>
  <OARC id="c" transition="T12" mission="1" />
</MCL>
