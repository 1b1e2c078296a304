# tools: see issues; filled in by its library.
