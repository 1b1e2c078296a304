<MCL>
  <TRANSITION id="t"/>
  <IARC id="a" mission="m" transition="t">
    <CONDITION onStatus="finished"/>
  </IARC>
</MCL>
