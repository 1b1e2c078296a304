<?xml version="1.0" encoding="UTF-8"?>
<!-- A TRACK mission's tasks never become done: T1 is dead, M2 never gets a token, M1's token is stuck. -->
<MCL>
  <TRANSITION id="T1"/>
  <IARC id="A1" mission="M1" transition="T1"><CONDITION onStatus="done" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A2" transition="T1" mission="M2"/>
  <MISSION mid="M1"><TRACK DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRACK></MISSION>
  <MISSION mid="M2"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="M1" id="1"/>
</MCL>
