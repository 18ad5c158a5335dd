# tests of src/analysis
