# filters: filled in by its owner
