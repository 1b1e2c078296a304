<?xml version="1.0" encoding="UTF-8"?>
<!-- A conflict: T1 and T2 both wait for A's task to be done; whichever fires takes the token. -->
<MCL>
  <TRANSITION id="T1"/>
  <TRANSITION id="T2"/>
  <IARC id="A1" mission="A" transition="T1"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A2" transition="T1" mission="B"/>
  <IARC id="A3" mission="A" transition="T2"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A4" transition="T2" mission="C"/>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="B"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="C"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="A" id="1"/>
</MCL>
