<?xml version="1.0" encoding="UTF-8"?>
<RPL>
  <ADD_ACTION parent="survey">
    <MISSION mid="extra">
      <TRAVEL DIMENSION="1" REFERENCE="INERTIAL">
        <POINT LAT="1" LON="2"/>
        <POINT LAT="3" LON="4"/>
      </TRAVEL>
    </MISSION>
  </ADD_ACTION>
  <ADD_ACTION>
    <TOKEN mid="extra" id="t9"/>
  </ADD_ACTION>
  <UPDATE_ACTION id="a1">
    <IARC id="a1" mission="visit" transition="go">
      <CONDITION onStatus="cancelled" scope="mission"/>
      <ACTION remove="one"/>
    </IARC>
  </UPDATE_ACTION>
  <UPDATE_ACTION id="visit">
    <MISSION mid="visit">
      <TRACK DIMENSION="0" REFERENCE="INERTIAL">
        <POINT LAT="35" LON="-120"/>
      </TRACK>
    </MISSION>
  </UPDATE_ACTION>
  <DELETE_ACTION id="o2" kind="OARC"/>
  <DELETE_ACTION id="t1"/>
</RPL>
