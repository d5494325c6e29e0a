/* A stand-in for Microsoft's sal.h (the source-code annotation language) so that
 * DirectXMath builds with g++ on Linux: DirectXMath.h includes "sal.h", and DirectXMath's
 * README asks non-Windows builds to supply one. Only the annotations DirectXMath and
 * SHMath/DirectXSH use are defined, each to nothing: they are static-analysis hints and
 * change no generated code. Used by bench/build.rs for the DirectXMath peer only. */
#ifndef SPHARM_BENCH_SAL_H
#define SPHARM_BENCH_SAL_H

#define _In_
#define _Out_
#define _Out_opt_
#define _Use_decl_annotations_
#define _In_reads_(n)
#define _In_reads_bytes_(n)
#define _Out_writes_(n)
#define _Out_writes_bytes_(n)
#define _Out_writes_opt_(n)
#define _Success_(expr)
#define _Analysis_assume_(expr)

#endif
