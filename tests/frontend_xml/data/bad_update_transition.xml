<RPL>
  <UPDATE_ACTION id="t">
    <TRANSITION id="t"/>
  </UPDATE_ACTION>
</RPL>
