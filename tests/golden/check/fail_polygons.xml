<MCL>
  <!-- a bow tie: edges 1-2 and 3-4 cross -->
  <MISSION mid="bowtie"><TRAVEL DIMENSION="2" REFERENCE="INERTIAL">
    <POINT LAT="0" LON="0" /><POINT LAT="1" LON="1" /><POINT LAT="0" LON="1" /><POINT LAT="1" LON="0" />
  </TRAVEL></MISSION>
  <!-- three points on one line: no area -->
  <MISSION mid="flat"><TRACK DIMENSION="2" REFERENCE="INERTIAL">
    <POINT LAT="0" LON="0" /><POINT LAT="1" LON="1" /><POINT LAT="2" LON="2" />
  </TRACK></MISSION>
</MCL>
