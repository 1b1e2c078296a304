# frontend: xml/ and text/ each one library; csl_frontend picks the syntax of a file.
add_subdirectory(xml)
add_subdirectory(text)
