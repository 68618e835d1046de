# registration: filled in by its owner
