<?xml version="1.0"?>
<!DOCTYPE MCL [ <!ENTITY secret SYSTEM "file:///etc/passwd"> ]>
<MCL><MISSION mid="&secret;"><TRAVEL DIMENSION="0" REFERENCE="INERTIAL"><POINT LAT="1" LON="1" /></TRAVEL></MISSION></MCL>
