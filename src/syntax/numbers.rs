//! Fast scanning of raw number lists (mesh2 vectors and indices).
