<?xml version="1.0" encoding="UTF-8"?>
<!-- A transition without input arcs is never enabled; a scope=mission todo test after remove all. -->
<MCL>
  <TRANSITION id="Orphan"/>
  <OARC id="A1" transition="Orphan" mission="B"/>
  <TRANSITION id="T1"/>
  <IARC id="A2" mission="A" transition="T1"><CONDITION onStatus="done" scope="mission"/><ACTION remove="all"/></IARC>
  <IARC id="A3" mission="A" transition="T1"><CONDITION onStatus="todo" scope="mission"/><ACTION remove="one"/></IARC>
  <OARC id="A4" transition="T1" mission="B"/>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="B"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="A" id="1"/>
</MCL>
