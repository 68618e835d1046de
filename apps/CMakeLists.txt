# apps: filled in by its owner
