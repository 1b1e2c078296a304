<?xml version="1.0" encoding="UTF-8"?>
<!-- A reachable deadlock: once T1 has taken A's token, T2 waits for A and B together forever. -->
<MCL>
  <TRANSITION id="T1"/>
  <TRANSITION id="T2"/>
  <IARC id="A1" mission="A" transition="T1"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A2" transition="T1" mission="B"/>
  <IARC id="A3" mission="B" transition="T2"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <IARC id="A4" mission="A" transition="T2"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A5" transition="T2" mission="C"/>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="B"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="C"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="A" id="1"/>
</MCL>
