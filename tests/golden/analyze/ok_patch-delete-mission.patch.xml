<?xml version="1.0" encoding="UTF-8"?>
<RPL>
  <DELETE_ACTION id="A" kind="MISSION"/>
</RPL>
