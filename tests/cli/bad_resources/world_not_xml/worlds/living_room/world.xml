This is not an MJCF file.
