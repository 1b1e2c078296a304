<?xml version="1.0"?>
<!DOCTYPE MCL SYSTEM "file:///etc/passwd">
<MCL><TRANSITION id="&undeclared;"/></MCL>
