<?xml version="1.0" encoding="UTF-8"?>
<!-- Unbounded growth: each firing of T1 gives A a new token and B one more. -->
<MCL>
  <TRANSITION id="T1"/>
  <IARC id="A1" mission="A" transition="T1"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A2" transition="T1" mission="A"/>
  <OARC id="A3" transition="T1" mission="B"/>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="B"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="A" id="1"/>
</MCL>
