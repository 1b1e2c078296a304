<?xml version="1.0" encoding="UTF-8"?>
<!-- Patch: a token on A enables T1 at once (its condition asks for a todo task); the patch also makes B grow without bound. -->
<MCL>
  <TRANSITION id="T1"/>
  <IARC id="A1" mission="A" transition="T1"><CONDITION onStatus="todo" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A2" transition="T1" mission="B"/>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="B"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
</MCL>
