"""Co-simulation: the emulated devices in separate processes around one physics world."""
