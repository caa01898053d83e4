//! Scene-description tests: small scenes evaluated end to end.
