<?xml version="1.0" encoding="UTF-8"?>
<RPL>
  <ADD_ACTION><TOKEN mid="A" id="9"/></ADD_ACTION>
  <ADD_ACTION><OARC id="Back" transition="T1" mission="A"/></ADD_ACTION>
</RPL>
