// Depth pre-pass: strands write depth only, so that the shading pass shades each sample's front strand once.
void main() {}
