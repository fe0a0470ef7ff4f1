//! prm planners: built in issue 3 (not yet implemented).
