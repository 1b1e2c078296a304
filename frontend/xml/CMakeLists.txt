# csl_frontend_xml: written by the XML front end.
