<?xml version="1.0" encoding="UTF-8"?>
<RPL>
  <ADD_ACTION><TOKEN mid="Nowhere" id="9"/></ADD_ACTION>
</RPL>
