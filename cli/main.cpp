// placeholder: the vamir command, filled in with the foundation's commands
int main() { return 0; }
