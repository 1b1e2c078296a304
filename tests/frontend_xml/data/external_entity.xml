<?xml version="1.0"?>
<!DOCTYPE MCL [
  <!ENTITY secret SYSTEM "file:///etc/passwd">
]>
<MCL><MISSION mid="&secret;"/></MCL>
