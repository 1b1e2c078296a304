<?xml version="1.0" encoding="UTF-8"?>
<!-- Patch that does not apply: it names a mission that does not exist. -->
<MCL>
  <MISSION mid="A"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="35.7" LON="-120.7"/></TRAVEL></MISSION>
</MCL>
