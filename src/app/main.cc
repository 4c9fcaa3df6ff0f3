// fleetplay: one process (threads and, in world sumo, worker processes of its own).
int fleetplay_main(int argc, char** argv);

int main(int argc, char** argv) { return fleetplay_main(argc, argv); }
