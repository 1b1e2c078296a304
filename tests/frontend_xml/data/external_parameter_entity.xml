<?xml version="1.0"?>
<!DOCTYPE MCL [
  <!ENTITY % remote SYSTEM "http://127.0.0.1:9/evil.dtd">
  %remote;
]>
<MCL/>
