<!-- What a patch can be refused for without the controller, in the XML names. -->
<RPL>
  <ADD_ACTION parent="20"><TOKEN mid="7" id="5" /></ADD_ACTION>
  <ADD_ACTION><MISSION mid="8"><TRAVEL DIMENSION="1" REFERENCE="INERTIAL"><POINT LAT="1" LON="1" /></TRAVEL></MISSION></ADD_ACTION>
  <ADD_ACTION><IARC id="9" mission="8" transition="4"><CONDITION timer="0" /></IARC></ADD_ACTION>
  <UPDATE_ACTION id="10"><IARC id="10" mission="8" transition="4"><CONDITION timer="-1" /></IARC></UPDATE_ACTION>
</RPL>
