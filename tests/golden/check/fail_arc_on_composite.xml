<MCL>
  <MISSION mid="group">
    <MISSION mid="inner"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7" /></TRAVEL></MISSION>
  </MISSION>
  <TRANSITION id="t" />
  <IARC id="a" mission="group" transition="t"><CONDITION onStatus="done" /></IARC>
  <OARC id="b" transition="t" mission="inner" />
  <TOKEN mid="group" id="1" />
</MCL>
