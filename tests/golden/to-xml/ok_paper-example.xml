<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's own XML example (section II.A), wrapped in <MCL>: a mission with id 7,
     a visit point, followed by a token/task. Accepted as written. -->
<MCL>
<MISSION mid="7">
  <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
    <POINT LAT="35.7163" LON="-120.7679" />
  </TRAVEL>
</MISSION>
<TOKEN mid="7" id="352" />
</MCL>
