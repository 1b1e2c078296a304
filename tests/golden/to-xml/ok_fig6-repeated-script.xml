<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 6 of the paper: the modified repeated script. Two areas must be swept every
     5 minutes. Tasks 1 and 2 start with tokens; every 300 s the transition fires, takes
     the tokens and creates a new task with a token in each area (tasks 3 and 4, ...).
     With one UAV the areas are swept one after the other; with two, in parallel. -->
<MCL>
  <TRANSITION id="Every5min" />
  <IARC id="W1" mission="Area1" transition="Every5min">
    <CONDITION timer="300" />
    <ACTION remove="all" />
  </IARC>
  <IARC id="W2" mission="Area2" transition="Every5min">
    <CONDITION timer="300" />
    <ACTION remove="all" />
  </IARC>
  <OARC id="R1" transition="Every5min" mission="Area1" />
  <OARC id="R2" transition="Every5min" mission="Area2" />
  <MISSION mid="Area1" name="Area 1">
    <TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="200">
      <POINT LAT="35.7100" LON="-120.7800" />
      <POINT LAT="35.7100" LON="-120.7700" />
      <POINT LAT="35.7160" LON="-120.7700" />
      <POINT LAT="35.7160" LON="-120.7800" />
    </TRAVEL>
  </MISSION>
  <MISSION mid="Area2" name="Area 2">
    <TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="200">
      <POINT LAT="35.7250" LON="-120.7600" />
      <POINT LAT="35.7250" LON="-120.7500" />
      <POINT LAT="35.7310" LON="-120.7550" />
    </TRAVEL>
  </MISSION>
  <TOKEN mid="Area1" id="1" />
  <TOKEN mid="Area2" id="2" />
</MCL>
