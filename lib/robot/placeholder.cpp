// Placeholder until the robot library lands.
namespace robot {}
