<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 2 of the paper: two missions that execute concurrently. Mission 7 (visit
     point) has three tasks, 1, 5 and 33: three visits to the same point; only task 33
     still holds a token. Mission 8 is a patrol line with one task. -->
<MCL>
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
  <TASK mid="7" id="1" />
  <TASK mid="7" id="5" />
  <TOKEN mid="7" id="33" />
  <TOKEN mid="8" id="40" />
</MCL>
