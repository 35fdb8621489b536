// Placeholder: written with the motion stage.
