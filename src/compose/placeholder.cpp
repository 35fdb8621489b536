// Placeholder so the compose library has a source until its first file lands; delete then.
