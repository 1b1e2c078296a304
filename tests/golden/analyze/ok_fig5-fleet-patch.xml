<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 5 of the paper: constrained concurrency. Two UAVs visit the border (Mission
     1, a visit line) at the same time: tasks 1 and 2 hold tokens. The input arc asks
     for the whole mission to be done (scope="mission") and removes all its tokens;
     then the two output arcs create one task each in Missions 2 and 3 (visit points). -->
<MCL>
  <TRANSITION id="T1" />
  <IARC id="A1" mission="1" transition="T1">
    <CONDITION onStatus="done" scope="mission" />
    <ACTION remove="all" />
  </IARC>
  <OARC id="A2" transition="T1" mission="2" />
  <OARC id="A3" transition="T1" mission="3" />
  <MISSION mid="1" name="Border">
    <TRAVEL DIMENSION="1" REFERENCE="INERTIAL">
      <POINT LAT="35.7000" LON="-120.7900" />
      <POINT LAT="35.7000" LON="-120.7500" />
    </TRAVEL>
  </MISSION>
  <MISSION mid="2" name="Point A">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
      <POINT LAT="35.7200" LON="-120.7800" />
    </TRAVEL>
  </MISSION>
  <MISSION mid="3" name="Point B">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
      <POINT LAT="35.7250" LON="-120.7550" />
    </TRAVEL>
  </MISSION>
  <TOKEN mid="1" id="1" />
  <TOKEN mid="1" id="2" />
</MCL>
