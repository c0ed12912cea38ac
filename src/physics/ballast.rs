//! Ballast: tank volumes for a desired heave, roll and pitch (reference §6).
