this is not a scene file
