<?xml version="1.0" encoding="UTF-8"?>
<!-- A survey: visit a point, then sweep an area and patrol a line; every 5 minutes
     start again. Children deliberately out of canonical order. -->
<MCL>
  <TOKEN mid="visit" id="t1"/>
  <MISSION mid="survey" name="Survey &amp; patrol">
    <MISSION mid="visit">
      <TRAVEL DIMENSION="0" REFERENCE="INERTIAL">
        <POINT LAT="35.7163" LON="-120.7679" ALT="100"/>
      </TRAVEL>
    </MISSION>
    <TRANSITION id="go"/>
    <MISSION mid="sweep">
      <TRAVEL DIMENSION="2" REFERENCE="INERTIAL" WIDTH="25">
        <POINT LAT="35.71" LON="-120.77"/>
        <POINT LAT="35.72" LON="-120.77"/>
        <POINT LAT="35.72" LON="-120.76"/>
      </TRAVEL>
    </MISSION>
    <IARC id="a1" mission="visit" transition="go">
      <CONDITION onStatus="done"/>
    </IARC>
    <OARC id="o1" transition="go" mission="sweep"/>
    <OARC id="o2" transition="go" mission="patrol"/>
    <MISSION mid="patrol">
      <TRACK DIMENSION="1" REFERENCE="INERTIAL" RADIUS="50">
        <POINT LAT="35.70" LON="-120.70"/>
        <POINT LAT="35.71" LON="-120.71"/>
      </TRACK>
    </MISSION>
  </MISSION>
  <TRANSITION id="again"/>
  <IARC id="a2" mission="patrol" transition="again">
    <CONDITION timer="300"/>
    <ACTION remove="all"/>
  </IARC>
  <OARC id="o3" transition="again" mission="visit"/>
  <TASK mid="sweep" id="t0"/>
  <MISSION mid="loiter">
    <TRACK DIMENSION="0" REFERENCE="INERTIAL" RADIUS="80">
      <POINT LAT="35.7" LON="-120.7"/>
    </TRACK>
  </MISSION>
</MCL>
