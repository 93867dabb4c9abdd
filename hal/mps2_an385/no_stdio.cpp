// librdimon's write() initialises newlib's stdio streams on first use by
// calling __sinit, which drags stdio's allocator (malloc, sbrk) into every
// image. Images here never use stdio streams, only write(); this empty
// __sinit keeps the allocator out, so the link's heap guard can reject any
// real use of malloc or sbrk.
struct _reent;
extern "C" void __sinit(_reent*) {}
