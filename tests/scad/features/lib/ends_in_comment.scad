x = 1;
// ends in a comment