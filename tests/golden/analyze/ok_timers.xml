<?xml version="1.0" encoding="UTF-8"?>
<!-- Timers: W1 is shorter than the Publisher period; W2 waits on mission E, which never holds a token, so its remove action never removes anything. -->
<MCL>
  <TRANSITION id="Tick"/>
  <IARC id="W1" mission="Area" transition="Tick"><CONDITION timer="0.1"/><ACTION remove="all"/></IARC>
  <IARC id="W2" mission="E" transition="Tick"><CONDITION timer="60"/><ACTION remove="one"/></IARC>
  <OARC id="R1" transition="Tick" mission="Area"/>
  <MISSION mid="Area"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="E"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="Area" id="1"/>
</MCL>
