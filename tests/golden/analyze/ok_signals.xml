<?xml version="1.0" encoding="UTF-8"?>
<!-- A loiter that moves on only when a signal is set: a note, no dead transition. Each
     time the signal is set again T fires again (a signal arc needs no token), so Chase
     can grow without bound: a true warning. -->
<MCL>
  <TRANSITION id="T"/>
  <IARC id="A" mission="Watch" transition="T">
    <CONDITION signal="intruder"/>
    <ACTION remove="one" clear="true"/>
  </IARC>
  <OARC id="O" transition="T" mission="Chase"/>
  <MISSION mid="Watch">
    <TRACK DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRACK>
  </MISSION>
  <MISSION mid="Chase">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL" SIGNAL="intruder"/>
  </MISSION>
  <TOKEN mid="Watch" id="1"/>
</MCL>
