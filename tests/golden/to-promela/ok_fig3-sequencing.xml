<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 3 of the paper: sequencing. Transition 4 joins Mission 7 (visit point) to
     Mission 8 (patrol line): each time a tokened task of Mission 7 is done, the
     transition fires, removes that token and creates a task with a token in Mission 8.
     Tasks 1 and 5 lost their tokens to past firings; task 25 lost its token to RPL;
     tasks 17 and 33 hold tokens. -->
<MCL>
  <TRANSITION id="4" />
  <IARC id="41" mission="7" transition="4">
    <CONDITION onStatus="done" scope="task" />
    <ACTION remove="one" />
  </IARC>
  <OARC id="42" transition="4" mission="8" />
  <MISSION mid="7" name="Mission 7">
    <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
      <POINT LAT="35.7163" LON="-120.7679" />
    </TRAVEL>
  </MISSION>
  <MISSION mid="8" name="Mission 8">
    <TRACK DIMENSION="1" REFERENCE="INERTIAL">
      <POINT LAT="35.7050" LON="-120.7800" />
      <POINT LAT="35.7250" LON="-120.7550" />
    </TRACK>
  </MISSION>
  <TOKEN mid="7" id="33" />
  <TOKEN mid="8" id="17" />
  <TASK mid="7" id="1" />
  <TASK mid="7" id="5" />
  <TASK mid="8" id="25" />
</MCL>
