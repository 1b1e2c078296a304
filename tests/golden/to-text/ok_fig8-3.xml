<?xml version="1.0" encoding="UTF-8"?>
<!-- Figure 8 of the paper, t5: the object moved; update the visit location. The task
     keeps its id and its vehicle (an update is not a delete followed by an add). -->
<RPL>
  <UPDATE_ACTION id="Look">
    <MISSION mid="Look" name="Object of interest">
      <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
        <POINT LAT="35.7200" LON="-120.7620" />
      </TRAVEL>
    </MISSION>
  </UPDATE_ACTION>
</RPL>
