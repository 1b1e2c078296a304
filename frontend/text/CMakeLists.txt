# csl_frontend_text: written by the text front end.
