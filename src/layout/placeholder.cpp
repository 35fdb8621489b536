// Placeholder so the layout library has a source until its first file lands; delete then.
