<MCL>
  <MISSION mid="1"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7" /></TRAVEL></MISSION>
  <TRANSITION id="t" />
  <IARC id="5" mission="99" transition="t"><CONDITION onStatus="done" /></IARC>
  <OARC id="6" transition="tt" mission="1" />
  <TOKEN mid="2" id="10" />
</MCL>
