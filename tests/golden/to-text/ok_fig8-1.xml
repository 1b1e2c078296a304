<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 8 of the paper, t1: starting from the Null controller, the operator asks
     for an area to be patrolled. -->
<RPL>
  <ADD_ACTION>
    <MISSION mid="Patrol" name="Area patrol">
      <TRACK DIMENSION="2" REFERENCE="INERTIAL">
        <POINT LAT="35.7100" LON="-120.7800" />
        <POINT LAT="35.7100" LON="-120.7600" />
        <POINT LAT="35.7250" LON="-120.7600" />
        <POINT LAT="35.7250" LON="-120.7800" />
      </TRACK>
    </MISSION>
  </ADD_ACTION>
  <ADD_ACTION>
    <TOKEN mid="Patrol" id="1" />
  </ADD_ACTION>
</RPL>
