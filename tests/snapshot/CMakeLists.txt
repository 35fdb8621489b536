# snapshot stage tests are added here as they land.
