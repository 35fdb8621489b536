// Placeholder so the render library has a source until its first file lands; delete then.
