<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 8 of the paper, t3: an object of interest was seen; terminate the area
     patrol and add a visit point to look at it. -->
<RPL>
  <DELETE_ACTION id="Patrol" kind="MISSION" />
  <ADD_ACTION>
    <MISSION mid="Look" name="Object of interest">
      <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
        <POINT LAT="35.7180" LON="-120.7650" />
      </TRAVEL>
    </MISSION>
  </ADD_ACTION>
  <ADD_ACTION>
    <TOKEN mid="Look" id="2" />
  </ADD_ACTION>
</RPL>
