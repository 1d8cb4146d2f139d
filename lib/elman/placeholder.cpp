// Placeholder until the Elman library lands.
namespace elman {}
