<?xml version="1.0" encoding="UTF-8"?>
<!-- onStatus=cancelled holds only after an RPL cancellation: reported as notes. -->
<MCL>
  <TRANSITION id="OnCancel"/>
  <IARC id="A1" mission="A" transition="OnCancel"><CONDITION onStatus="cancelled" scope="task"/><ACTION remove="one"/></IARC>
  <OARC id="A2" transition="OnCancel" mission="B"/>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <MISSION mid="B"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
  <TOKEN mid="A" id="1"/>
</MCL>
