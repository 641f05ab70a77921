/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) kernels_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f14 CASADI_PREFIX(f14)
#define casadi_f15 CASADI_PREFIX(f15)
#define casadi_f16 CASADI_PREFIX(f16)
#define casadi_f17 CASADI_PREFIX(f17)
#define casadi_f18 CASADI_PREFIX(f18)
#define casadi_f19 CASADI_PREFIX(f19)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f20 CASADI_PREFIX(f20)
#define casadi_f21 CASADI_PREFIX(f21)
#define casadi_f22 CASADI_PREFIX(f22)
#define casadi_f23 CASADI_PREFIX(f23)
#define casadi_f24 CASADI_PREFIX(f24)
#define casadi_f25 CASADI_PREFIX(f25)
#define casadi_f26 CASADI_PREFIX(f26)
#define casadi_f27 CASADI_PREFIX(f27)
#define casadi_f28 CASADI_PREFIX(f28)
#define casadi_f29 CASADI_PREFIX(f29)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f30 CASADI_PREFIX(f30)
#define casadi_f31 CASADI_PREFIX(f31)
#define casadi_f32 CASADI_PREFIX(f32)
#define casadi_f33 CASADI_PREFIX(f33)
#define casadi_f34 CASADI_PREFIX(f34)
#define casadi_f35 CASADI_PREFIX(f35)
#define casadi_f36 CASADI_PREFIX(f36)
#define casadi_f37 CASADI_PREFIX(f37)
#define casadi_f38 CASADI_PREFIX(f38)
#define casadi_f39 CASADI_PREFIX(f39)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f40 CASADI_PREFIX(f40)
#define casadi_f41 CASADI_PREFIX(f41)
#define casadi_f42 CASADI_PREFIX(f42)
#define casadi_f43 CASADI_PREFIX(f43)
#define casadi_f44 CASADI_PREFIX(f44)
#define casadi_f45 CASADI_PREFIX(f45)
#define casadi_f46 CASADI_PREFIX(f46)
#define casadi_f47 CASADI_PREFIX(f47)
#define casadi_f48 CASADI_PREFIX(f48)
#define casadi_f49 CASADI_PREFIX(f49)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f50 CASADI_PREFIX(f50)
#define casadi_f51 CASADI_PREFIX(f51)
#define casadi_f52 CASADI_PREFIX(f52)
#define casadi_f53 CASADI_PREFIX(f53)
#define casadi_f54 CASADI_PREFIX(f54)
#define casadi_f55 CASADI_PREFIX(f55)
#define casadi_f56 CASADI_PREFIX(f56)
#define casadi_f57 CASADI_PREFIX(f57)
#define casadi_f58 CASADI_PREFIX(f58)
#define casadi_f59 CASADI_PREFIX(f59)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f60 CASADI_PREFIX(f60)
#define casadi_f61 CASADI_PREFIX(f61)
#define casadi_f62 CASADI_PREFIX(f62)
#define casadi_f63 CASADI_PREFIX(f63)
#define casadi_f64 CASADI_PREFIX(f64)
#define casadi_f65 CASADI_PREFIX(f65)
#define casadi_f66 CASADI_PREFIX(f66)
#define casadi_f67 CASADI_PREFIX(f67)
#define casadi_f68 CASADI_PREFIX(f68)
#define casadi_f69 CASADI_PREFIX(f69)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f70 CASADI_PREFIX(f70)
#define casadi_f71 CASADI_PREFIX(f71)
#define casadi_f72 CASADI_PREFIX(f72)
#define casadi_f73 CASADI_PREFIX(f73)
#define casadi_f74 CASADI_PREFIX(f74)
#define casadi_f75 CASADI_PREFIX(f75)
#define casadi_f76 CASADI_PREFIX(f76)
#define casadi_f77 CASADI_PREFIX(f77)
#define casadi_f78 CASADI_PREFIX(f78)
#define casadi_f79 CASADI_PREFIX(f79)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f80 CASADI_PREFIX(f80)
#define casadi_f81 CASADI_PREFIX(f81)
#define casadi_f82 CASADI_PREFIX(f82)
#define casadi_f83 CASADI_PREFIX(f83)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s12 CASADI_PREFIX(s12)
#define casadi_s13 CASADI_PREFIX(s13)
#define casadi_s14 CASADI_PREFIX(s14)
#define casadi_s15 CASADI_PREFIX(s15)
#define casadi_s16 CASADI_PREFIX(s16)
#define casadi_s17 CASADI_PREFIX(s17)
#define casadi_s18 CASADI_PREFIX(s18)
#define casadi_s19 CASADI_PREFIX(s19)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s20 CASADI_PREFIX(s20)
#define casadi_s21 CASADI_PREFIX(s21)
#define casadi_s22 CASADI_PREFIX(s22)
#define casadi_s23 CASADI_PREFIX(s23)
#define casadi_s24 CASADI_PREFIX(s24)
#define casadi_s25 CASADI_PREFIX(s25)
#define casadi_s26 CASADI_PREFIX(s26)
#define casadi_s27 CASADI_PREFIX(s27)
#define casadi_s28 CASADI_PREFIX(s28)
#define casadi_s29 CASADI_PREFIX(s29)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s30 CASADI_PREFIX(s30)
#define casadi_s31 CASADI_PREFIX(s31)
#define casadi_s32 CASADI_PREFIX(s32)
#define casadi_s33 CASADI_PREFIX(s33)
#define casadi_s34 CASADI_PREFIX(s34)
#define casadi_s35 CASADI_PREFIX(s35)
#define casadi_s36 CASADI_PREFIX(s36)
#define casadi_s37 CASADI_PREFIX(s37)
#define casadi_s38 CASADI_PREFIX(s38)
#define casadi_s39 CASADI_PREFIX(s39)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s40 CASADI_PREFIX(s40)
#define casadi_s41 CASADI_PREFIX(s41)
#define casadi_s42 CASADI_PREFIX(s42)
#define casadi_s43 CASADI_PREFIX(s43)
#define casadi_s44 CASADI_PREFIX(s44)
#define casadi_s45 CASADI_PREFIX(s45)
#define casadi_s46 CASADI_PREFIX(s46)
#define casadi_s47 CASADI_PREFIX(s47)
#define casadi_s48 CASADI_PREFIX(s48)
#define casadi_s49 CASADI_PREFIX(s49)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s50 CASADI_PREFIX(s50)
#define casadi_s51 CASADI_PREFIX(s51)
#define casadi_s52 CASADI_PREFIX(s52)
#define casadi_s53 CASADI_PREFIX(s53)
#define casadi_s54 CASADI_PREFIX(s54)
#define casadi_s55 CASADI_PREFIX(s55)
#define casadi_s56 CASADI_PREFIX(s56)
#define casadi_s57 CASADI_PREFIX(s57)
#define casadi_s58 CASADI_PREFIX(s58)
#define casadi_s59 CASADI_PREFIX(s59)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s60 CASADI_PREFIX(s60)
#define casadi_s61 CASADI_PREFIX(s61)
#define casadi_s62 CASADI_PREFIX(s62)
#define casadi_s63 CASADI_PREFIX(s63)
#define casadi_s64 CASADI_PREFIX(s64)
#define casadi_s65 CASADI_PREFIX(s65)
#define casadi_s66 CASADI_PREFIX(s66)
#define casadi_s67 CASADI_PREFIX(s67)
#define casadi_s68 CASADI_PREFIX(s68)
#define casadi_s69 CASADI_PREFIX(s69)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s70 CASADI_PREFIX(s70)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

#ifndef casadi_inf
  #define casadi_inf INFINITY
#endif

#ifndef casadi_nan
  #define casadi_nan NAN
#endif

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void kernels_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int kernels_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int kernels_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {7, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {1, 1, 1};
static const casadi_int casadi_s4[3] = {2, 1, 1};
static const casadi_int casadi_s5[3] = {10, 1, 1};
static const casadi_int casadi_s6[3] = {24, 1, 1};
static const casadi_int casadi_s7[3] = {6, 1, 1};
static const casadi_int casadi_s8[3] = {18, 1, 1};
static const casadi_int casadi_s9[3] = {49, 1, 1};
static const casadi_int casadi_s10[3] = {190, 1, 1};
static const casadi_int casadi_s11[3] = {9, 1, 1};
static const casadi_int casadi_s12[3] = {3, 4096, 1};
static const casadi_int casadi_s13[3] = {1, 4096, 1};
static const casadi_int casadi_s14[3] = {9, 4096, 1};
static const casadi_int casadi_s15[3] = {6, 4096, 1};
static const casadi_int casadi_s16[3] = {3, 128, 1};
static const casadi_int casadi_s17[3] = {1, 128, 1};
static const casadi_int casadi_s18[3] = {9, 128, 1};
static const casadi_int casadi_s19[3] = {6, 128, 1};
static const casadi_int casadi_s20[3] = {5, 1, 1};
static const casadi_int casadi_s21[3] = {5, 4096, 1};
static const casadi_int casadi_s22[3] = {7, 4096, 1};
static const casadi_int casadi_s23[3] = {4, 4096, 1};
static const casadi_int casadi_s24[3] = {5, 128, 1};
static const casadi_int casadi_s25[3] = {7, 128, 1};
static const casadi_int casadi_s26[3] = {4, 128, 1};
static const casadi_int casadi_s27[3] = {11, 1, 1};
static const casadi_int casadi_s28[3] = {11, 4096, 1};
static const casadi_int casadi_s29[3] = {11, 128, 1};
static const casadi_int casadi_s30[3] = {15, 1, 1};
static const casadi_int casadi_s31[3] = {15, 4096, 1};
static const casadi_int casadi_s32[3] = {15, 128, 1};
static const casadi_int casadi_s33[3] = {16, 1, 1};
static const casadi_int casadi_s34[3] = {49, 4096, 1};
static const casadi_int casadi_s35[3] = {2, 4096, 1};
static const casadi_int casadi_s36[3] = {16, 4096, 1};
static const casadi_int casadi_s37[3] = {10, 4096, 1};
static const casadi_int casadi_s38[3] = {24, 4096, 1};
static const casadi_int casadi_s39[3] = {49, 128, 1};
static const casadi_int casadi_s40[3] = {2, 128, 1};
static const casadi_int casadi_s41[3] = {16, 128, 1};
static const casadi_int casadi_s42[3] = {10, 128, 1};
static const casadi_int casadi_s43[3] = {24, 128, 1};
static const casadi_int casadi_s44[3] = {21, 1, 1};
static const casadi_int casadi_s45[3] = {21, 4096, 1};
static const casadi_int casadi_s46[3] = {21, 128, 1};
static const casadi_int casadi_s47[3] = {13, 1, 1};
static const casadi_int casadi_s48[3] = {13, 4096, 1};
static const casadi_int casadi_s49[3] = {13, 128, 1};
static const casadi_int casadi_s50[3] = {37, 1, 1};
static const casadi_int casadi_s51[3] = {37, 4096, 1};
static const casadi_int casadi_s52[3] = {37, 128, 1};
static const casadi_int casadi_s53[3] = {25, 1, 1};
static const casadi_int casadi_s54[3] = {25, 4096, 1};
static const casadi_int casadi_s55[3] = {25, 128, 1};
static const casadi_int casadi_s56[3] = {52, 1, 1};
static const casadi_int casadi_s57[3] = {52, 4096, 1};
static const casadi_int casadi_s58[3] = {52, 128, 1};
static const casadi_int casadi_s59[3] = {23, 1, 1};
static const casadi_int casadi_s60[3] = {23, 4096, 1};
static const casadi_int casadi_s61[3] = {23, 128, 1};
static const casadi_int casadi_s62[3] = {35, 1, 1};
static const casadi_int casadi_s63[3] = {35, 4096, 1};
static const casadi_int casadi_s64[3] = {35, 128, 1};
static const casadi_int casadi_s65[3] = {22, 1, 1};
static const casadi_int casadi_s66[3] = {22, 4096, 1};
static const casadi_int casadi_s67[3] = {22, 128, 1};
static const casadi_int casadi_s68[3] = {14, 1, 1};
static const casadi_int casadi_s69[3] = {14, 4096, 1};
static const casadi_int casadi_s70[3] = {14, 128, 1};

/* pose:(geom[7],h[3],alpha[3])->(theta[4],psi,s[2],points[10],theta_lower[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a03=(a01*a02);
  a03=(-a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a00);
  a05=(a02*a05);
  a05=(a04-a05);
  a03=atan2(a03,a05);
  a06=arg[1]? arg[1][0] : 0;
  a07=arg[1]? arg[1][1] : 0;
  a08=(a06-a07);
  a09=arg[0]? arg[0][4] : 0;
  a10=arg[2]? arg[2][0] : 0;
  a10=cos(a10);
  a11=arg[2]? arg[2][1] : 0;
  a11=cos(a11);
  a12=(a10-a11);
  a12=(a09*a12);
  a08=(a08+a12);
  a05=casadi_sq(a05);
  a01=casadi_sq(a01);
  a12=casadi_sq(a02);
  a01=(a01*a12);
  a05=(a05+a01);
  a05=sqrt(a05);
  a08=(a08/a05);
  a05=asin(a08);
  a01=(a03+a05);
  a12=(-a01);
  if (res[0]!=0) res[0][0]=a12;
  a00=(a01-a00);
  a12=(-a00);
  if (res[0]!=0) res[0][1]=a12;
  a12=arg[0]? arg[0][6] : 0;
  a13=sin(a12);
  a14=arg[0]? arg[0][3] : 0;
  a15=(a13*a14);
  a16=arg[0]? arg[0][2] : 0;
  a17=cos(a12);
  a17=(a14*a17);
  a17=(a16-a17);
  a15=atan2(a15,a17);
  a18=sin(a00);
  a18=(a02*a18);
  a07=(a18-a07);
  a19=arg[1]? arg[1][2] : 0;
  a07=(a07+a19);
  a19=arg[2]? arg[2][2] : 0;
  a19=cos(a19);
  a11=(a11-a19);
  a11=(a09*a11);
  a07=(a07-a11);
  a17=casadi_sq(a17);
  a13=casadi_sq(a13);
  a11=casadi_sq(a14);
  a13=(a13*a11);
  a17=(a17+a13);
  a17=sqrt(a17);
  a07=(a07/a17);
  a17=asin(a07);
  a13=(a15-a17);
  a11=-3.1415926535897931e+00;
  a13=(a13+a11);
  a19=(-a13);
  if (res[0]!=0) res[0][2]=a19;
  a13=(a13+a12);
  a13=(-a13);
  if (res[0]!=0) res[0][3]=a13;
  a11=(a12+a11);
  a13=asin(a07);
  a19=(a13-a15);
  a11=(a11-a19);
  a11=(a11-a01);
  if (res[1]!=0) res[1][0]=a11;
  a08=(-a08);
  if (res[2]!=0) res[2][0]=a08;
  a07=(-a07);
  if (res[2]!=0) res[2][1]=a07;
  a07=0.;
  if (res[3]!=0) res[3][0]=a07;
  a10=(a10*a09);
  a06=(a06+a10);
  if (res[3]!=0) res[3][1]=a06;
  a10=cos(a01);
  a10=(a04*a10);
  a00=cos(a00);
  a02=(a02*a00);
  a02=(a10-a02);
  if (res[3]!=0) res[3][2]=a02;
  a01=sin(a01);
  a04=(a04*a01);
  a06=(a06-a04);
  a18=(a18+a06);
  if (res[3]!=0) res[3][3]=a18;
  a15=(a15+a12);
  a13=(a15-a13);
  a12=cos(a13);
  a12=(a14*a12);
  a12=(a10-a12);
  a18=cos(a19);
  a18=(a16*a18);
  a18=(a12+a18);
  if (res[3]!=0) res[3][4]=a18;
  a13=sin(a13);
  a14=(a14*a13);
  a14=(a06+a14);
  a19=sin(a19);
  a16=(a16*a19);
  a16=(a14+a16);
  if (res[3]!=0) res[3][5]=a16;
  if (res[3]!=0) res[3][6]=a12;
  if (res[3]!=0) res[3][7]=a14;
  if (res[3]!=0) res[3][8]=a10;
  if (res[3]!=0) res[3][9]=a06;
  a06=3.1415926535897931e+00;
  a06=(a06+a05);
  a06=(a06-a03);
  if (res[4]!=0) res[4][0]=a06;
  a17=(a17+a15);
  a17=(-a17);
  if (res[4]!=0) res[4][1]=a17;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pose_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pose_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pose_incref(void) {
}

CASADI_SYMBOL_EXPORT void pose_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pose_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int pose_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real pose_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "h";
    case 2: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "s";
    case 3: return "points";
    case 4: return "theta_lower";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s4;
    case 3: return casadi_s5;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pose_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* vertical:(geom[7],theta[2],angles[3],lam,loads[3],M_k)->(Z[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[1]? arg[1][1] : 0;
  a01=cos(a00);
  a02=arg[0]? arg[0][3] : 0;
  a03=(a01*a02);
  a04=arg[5]? arg[5][0] : 0;
  a05=(a03*a04);
  a06=arg[3]? arg[3][0] : 0;
  a07=arg[0]? arg[0][4] : 0;
  a08=(a06*a07);
  a09=arg[2]? arg[2][2] : 0;
  a09=sin(a09);
  a10=(a08*a09);
  a11=(a10*a04);
  a12=(a05+a11);
  a13=arg[0]? arg[0][0] : 0;
  a14=arg[1]? arg[1][0] : 0;
  a15=cos(a14);
  a13=(a13*a15);
  a15=arg[0]? arg[0][2] : 0;
  a16=arg[0]? arg[0][6] : 0;
  a00=(a00+a16);
  a00=cos(a00);
  a15=(a15*a00);
  a00=arg[4]? arg[4][1] : 0;
  a16=(a15*a00);
  a17=(a13*a16);
  a18=(a03*a00);
  a19=arg[0]? arg[0][1] : 0;
  a20=arg[0]? arg[0][5] : 0;
  a14=(a14+a20);
  a14=cos(a14);
  a19=(a19*a14);
  a14=(a18*a19);
  a17=(a17+a14);
  a14=(a13*a18);
  a17=(a17-a14);
  a14=(a16*a19);
  a17=(a17-a14);
  a12=(a12+a17);
  a14=(a15*a04);
  a12=(a12-a14);
  a20=(a10*a13);
  a21=(a20*a00);
  a12=(a12-a21);
  a22=(a10*a19);
  a23=(a22*a00);
  a24=(2.*a23);
  a12=(a12+a24);
  a24=arg[4]? arg[4][0] : 0;
  a25=(a22*a24);
  a12=(a12+a25);
  a25=arg[2]? arg[2][1] : 0;
  a25=sin(a25);
  a26=(a08*a15);
  a27=(a25*a26);
  a28=(a27*a24);
  a12=(a12+a28);
  a28=arg[4]? arg[4][2] : 0;
  a28=(a24*a28);
  a29=(a28*a19);
  a12=(a12+a29);
  a29=(2.*a08);
  a30=(a25*a29);
  a31=(a30*a16);
  a12=(a12+a31);
  a31=(a19*a04);
  a12=(a12+a31);
  a31=(a08*a04);
  a32=(a25*a31);
  a12=(a12-a32);
  a32=(a28*a08);
  a33=(a25*a32);
  a12=(a12-a33);
  a33=(a15*a19);
  a34=(a33*a24);
  a12=(a12-a34);
  a06=casadi_sq(a06);
  a09=(a09*a06);
  a07=casadi_sq(a07);
  a09=(a09*a07);
  a07=(a25*a09);
  a06=3.;
  a06=(a06*a00);
  a34=(a07*a06);
  a12=(a12-a34);
  a34=(a07*a24);
  a12=(a12-a34);
  a30=(a18*a30);
  a12=(a12-a30);
  a22=(a22+a27);
  a27=arg[2]? arg[2][0] : 0;
  a27=sin(a27);
  a09=(a09*a27);
  a22=(a22+a09);
  a30=(a13*a15);
  a22=(a22+a30);
  a22=(a22-a20);
  a26=(a26*a27);
  a22=(a22-a26);
  a22=(a22-a33);
  a22=(a22-a07);
  a19=(a03*a19);
  a22=(a22+a19);
  a08=(a03*a08);
  a19=(a27*a08);
  a22=(a22+a19);
  a19=(a03*a13);
  a22=(a22-a19);
  a25=(a25*a08);
  a22=(a22-a25);
  a12=(a12/a22);
  if (res[0]!=0) res[0][0]=a12;
  a14=(a14+a23);
  a14=(a14+a17);
  a14=(a14-a05);
  a14=(a14-a11);
  a11=-2.;
  a11=(a11*a21);
  a14=(a14+a11);
  a06=(a09*a06);
  a14=(a14+a06);
  a09=(a09*a24);
  a14=(a14+a09);
  a31=(a31*a27);
  a14=(a14+a31);
  a32=(a32*a27);
  a14=(a14+a32);
  a27=(a27*a29);
  a18=(a18*a27);
  a14=(a14+a18);
  a30=(a30*a24);
  a14=(a14+a30);
  a20=(a20*a24);
  a14=(a14-a20);
  a26=(a26*a24);
  a14=(a14-a26);
  a26=(a13*a28);
  a14=(a14-a26);
  a13=(a13*a04);
  a14=(a14-a13);
  a27=(a16*a27);
  a14=(a14-a27);
  a14=(a14/a22);
  if (res[0]!=0) res[0][1]=a14;
  a24=(a01*a24);
  a24=(a24*a02);
  a28=(a28+a16);
  a28=(a28+a04);
  a24=(a24-a28);
  a01=(a01*a00);
  a01=(a01*a02);
  a24=(a24+a01);
  a03=(a03+a10);
  a03=(a03-a15);
  a24=(a24/a03);
  if (res[0]!=0) res[0][2]=a24;
  return 0;
}

CASADI_SYMBOL_EXPORT int vertical(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int vertical_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void vertical_release(int mem) {
}

CASADI_SYMBOL_EXPORT void vertical_incref(void) {
}

CASADI_SYMBOL_EXPORT void vertical_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int vertical_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int vertical_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real vertical_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* vertical_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "lam";
    case 4: return "loads";
    case 5: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* vertical_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* vertical_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s1;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* vertical_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int vertical_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int vertical_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pressed_A:(geom[7],theta[2],angles[3],loads[3],M_k,T[3])->(N[3],T_pressed) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67;
  a00=arg[2]? arg[2][2] : 0;
  a01=cos(a00);
  a02=arg[0]? arg[0][4] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][2] : 0;
  a05=arg[1]? arg[1][1] : 0;
  a06=arg[0]? arg[0][6] : 0;
  a06=(a05+a06);
  a07=sin(a06);
  a07=(a04*a07);
  a08=(a03+a07);
  a09=arg[0]? arg[0][3] : 0;
  a10=sin(a05);
  a10=(a09*a10);
  a08=(a08-a10);
  a11=arg[5]? arg[5][2] : 0;
  a12=(a01*a11);
  a13=(a08*a12);
  a14=arg[4]? arg[4][0] : 0;
  a13=(a13-a14);
  a05=cos(a05);
  a09=(a09*a05);
  a05=arg[3]? arg[3][0] : 0;
  a15=(a09*a05);
  a13=(a13+a15);
  a00=sin(a00);
  a15=(a00*a02);
  a16=(a09+a15);
  a06=cos(a06);
  a04=(a04*a06);
  a16=(a16-a04);
  a11=(a00*a11);
  a06=(a16*a11);
  a13=(a13+a06);
  a06=arg[3]? arg[3][2] : 0;
  a06=(a05*a06);
  a13=(a13-a06);
  a06=arg[3]? arg[3][1] : 0;
  a17=(a04-a09);
  a17=(a06*a17);
  a13=(a13-a17);
  a17=arg[2]? arg[2][0] : 0;
  a18=sin(a17);
  a19=casadi_sq(a18);
  a20=arg[2]? arg[2][1] : 0;
  a21=cos(a20);
  a22=(a15*a21);
  a23=(a19*a22);
  a17=cos(a17);
  a24=casadi_sq(a17);
  a22=(a24*a22);
  a25=(a23+a22);
  a20=sin(a20);
  a26=(a03*a20);
  a27=(a19*a26);
  a25=(a25-a27);
  a26=(a24*a26);
  a25=(a25-a26);
  a28=(a17*a21);
  a29=arg[0]? arg[0][1] : 0;
  a30=arg[1]? arg[1][0] : 0;
  a31=arg[0]? arg[0][5] : 0;
  a31=(a30+a31);
  a32=cos(a31);
  a32=(a29*a32);
  a33=(a28*a32);
  a34=(a01*a33);
  a25=(a25+a34);
  a34=(a20*a18);
  a35=arg[0]? arg[0][0] : 0;
  a36=cos(a30);
  a36=(a35*a36);
  a37=(a01*a36);
  a38=(a34*a37);
  a25=(a25+a38);
  a30=sin(a30);
  a35=(a35*a30);
  a30=(a00*a35);
  a38=(a28*a30);
  a25=(a25+a38);
  a31=sin(a31);
  a29=(a29*a31);
  a31=(a17*a20);
  a38=(a01*a31);
  a39=(a29*a38);
  a25=(a25+a39);
  a39=(a00*a18);
  a40=(a20*a29);
  a41=(a39*a40);
  a25=(a25+a41);
  a41=(a21*a32);
  a42=(a39*a41);
  a25=(a25+a42);
  a38=(a35*a38);
  a25=(a25-a38);
  a38=(a21*a36);
  a39=(a38*a39);
  a25=(a25-a39);
  a25=(a13*a25);
  a39=arg[5]? arg[5][1] : 0;
  a42=(a21*a39);
  a12=(a42+a12);
  a43=(a00*a10);
  a44=(a18*a41);
  a45=(a43*a44);
  a46=(a18*a40);
  a47=(a43*a46);
  a45=(a45+a47);
  a47=(a01*a09);
  a48=(a47*a44);
  a45=(a45+a48);
  a48=(a47*a46);
  a45=(a45+a48);
  a48=(a00*a07);
  a49=(a48*a44);
  a45=(a45-a49);
  a49=(a48*a46);
  a45=(a45-a49);
  a49=(a01*a04);
  a44=(a49*a44);
  a45=(a45-a44);
  a46=(a49*a46);
  a45=(a45-a46);
  a46=(a03*a21);
  a44=(a09*a46);
  a50=(a24*a44);
  a50=(a45+a50);
  a51=(a10*a23);
  a50=(a50+a51);
  a51=(a10*a22);
  a50=(a50+a51);
  a51=(a43*a28);
  a52=(a35*a51);
  a50=(a50+a52);
  a52=(a47*a28);
  a53=(a35*a52);
  a50=(a50+a53);
  a53=(a18*a38);
  a54=(a48*a53);
  a50=(a50+a54);
  a54=(a49*a53);
  a50=(a50+a54);
  a44=(a19*a44);
  a50=(a50+a44);
  a46=(a04*a46);
  a44=(a24*a46);
  a50=(a50-a44);
  a23=(a07*a23);
  a50=(a50-a23);
  a22=(a07*a22);
  a50=(a50-a22);
  a22=(a28*a48);
  a23=(a35*a22);
  a50=(a50-a23);
  a23=(a28*a49);
  a44=(a35*a23);
  a50=(a50-a44);
  a44=(a43*a53);
  a50=(a50-a44);
  a53=(a47*a53);
  a50=(a50-a53);
  a46=(a19*a46);
  a50=(a50-a46);
  a50=(a12*a50);
  a25=(a25+a50);
  a39=(a20*a39);
  a11=(a39+a11);
  a11=(a11+a05);
  a05=3.;
  a05=(a05*a06);
  a11=(a11+a05);
  a05=(a48*a31);
  a50=(a29*a05);
  a46=(a49*a31);
  a53=(a29*a46);
  a44=(a50+a53);
  a54=(a48*a33);
  a44=(a44+a54);
  a55=(a49*a33);
  a44=(a44+a55);
  a56=(a43*a31);
  a57=(a29*a56);
  a44=(a44-a57);
  a58=(a47*a31);
  a59=(a29*a58);
  a44=(a44-a59);
  a60=(a43*a33);
  a44=(a44-a60);
  a61=(a47*a33);
  a44=(a44-a61);
  a62=(a20*a15);
  a63=(a10*a62);
  a64=(a24*a63);
  a44=(a44+a64);
  a64=(a09*a27);
  a44=(a44+a64);
  a64=(a09*a26);
  a44=(a44+a64);
  a64=(a35*a56);
  a44=(a44+a64);
  a64=(a35*a58);
  a44=(a44+a64);
  a64=(a34*a48);
  a65=(a36*a64);
  a44=(a44+a65);
  a65=(a34*a49);
  a66=(a36*a65);
  a44=(a44+a66);
  a63=(a19*a63);
  a44=(a44+a63);
  a62=(a07*a62);
  a63=(a24*a62);
  a44=(a44-a63);
  a27=(a04*a27);
  a44=(a44-a27);
  a26=(a04*a26);
  a44=(a44-a26);
  a26=(a35*a05);
  a44=(a44-a26);
  a26=(a35*a46);
  a44=(a44-a26);
  a26=(a43*a34);
  a27=(a36*a26);
  a44=(a44-a27);
  a34=(a34*a47);
  a27=(a36*a34);
  a44=(a44-a27);
  a62=(a19*a62);
  a44=(a44-a62);
  a44=(a11*a44);
  a25=(a25+a44);
  a44=(a20*a02);
  a62=(a32-a44);
  a39=(a62*a39);
  a39=(a39-a14);
  a14=(a36*a06);
  a39=(a39+a14);
  a32=(a32*a06);
  a39=(a39+a32);
  a32=(a21*a02);
  a06=(a32+a29);
  a42=(a42*a06);
  a39=(a39-a42);
  a64=(a64+a65);
  a64=(a64+a22);
  a64=(a64+a23);
  a64=(a64-a26);
  a64=(a64-a34);
  a64=(a64-a51);
  a64=(a64-a52);
  a64=(a39*a64);
  a25=(a25-a64);
  a64=(a18*a02);
  a64=(a36-a64);
  a34=(a17*a64);
  a26=(a17*a02);
  a65=(a35+a26);
  a42=(a18*a65);
  a34=(a34+a42);
  a42=(a01*a34);
  a42=(a28-a42);
  a14=(a21*a42);
  a62=(a62*a21);
  a06=(a20*a06);
  a62=(a62+a06);
  a06=(a62*a01);
  a27=(a17*a06);
  a14=(a14-a27);
  a08=(a00*a08);
  a16=(a01*a16);
  a08=(a08-a16);
  a16=(a08*a34);
  a27=(a18*a16);
  a14=(a14-a27);
  a14=(a20*a14);
  a65=(a17*a65);
  a64=(a18*a64);
  a65=(a65-a64);
  a64=(a08*a65);
  a06=(a06-a64);
  a34=(a00*a34);
  a34=(a31-a34);
  a06=(a06*a34);
  a14=(a14+a06);
  a06=(a62*a42);
  a34=(a16*a65);
  a06=(a06+a34);
  a06=(a00*a06);
  a14=(a14-a06);
  a16=(a17*a16);
  a42=(a20*a42);
  a16=(a16+a42);
  a42=(a17*a62);
  a42=(a42*a00);
  a16=(a16-a42);
  a16=(a21*a16);
  a14=(a14-a16);
  a16=(a24*a62);
  a16=(a16*a08);
  a14=(a14+a16);
  a08=(a18*a08);
  a62=(a62*a18);
  a65=(a21*a65);
  a62=(a62+a65);
  a08=(a08*a62);
  a14=(a14+a08);
  a25=(a25/a14);
  if (res[0]!=0) res[0][0]=a25;
  a25=(a48*a19);
  a08=(a49*a19);
  a62=(a25+a08);
  a65=(a24*a48);
  a62=(a62+a65);
  a16=(a24*a49);
  a62=(a62+a16);
  a42=(a47*a19);
  a62=(a62-a42);
  a06=(a24*a43);
  a62=(a62-a06);
  a34=(a24*a47);
  a62=(a62-a34);
  a64=(a43*a19);
  a62=(a62-a64);
  a62=(a39*a62);
  a27=(a25*a35);
  a63=(a25*a26);
  a27=(a27+a63);
  a63=(a08*a35);
  a27=(a27+a63);
  a63=(a08*a26);
  a27=(a27+a63);
  a63=(a65*a35);
  a27=(a27+a63);
  a63=(a16*a35);
  a27=(a27+a63);
  a63=casadi_sq(a17);
  a17=(a17*a63);
  a63=(a17*a15);
  a66=(a63*a07);
  a27=(a27+a66);
  a66=(a17*a03);
  a67=(a66*a04);
  a27=(a27+a67);
  a67=(a42*a35);
  a27=(a27-a67);
  a67=(a42*a26);
  a27=(a27-a67);
  a67=(a06*a35);
  a27=(a27-a67);
  a67=(a34*a35);
  a27=(a27-a67);
  a67=(a63*a10);
  a27=(a27-a67);
  a66=(a66*a09);
  a27=(a27-a66);
  a66=(a35*a64);
  a27=(a27-a66);
  a66=(a26*a64);
  a27=(a27-a66);
  a27=(a12*a27);
  a62=(a62+a27);
  a27=casadi_sq(a18);
  a27=(a18*a27);
  a03=(a27*a03);
  a63=(a63-a03);
  a66=(a24*a37);
  a63=(a63+a66);
  a66=(a24*a30);
  a63=(a63+a66);
  a26=(a26*a19);
  a66=(a26*a00);
  a63=(a63+a66);
  a66=(a19*a37);
  a63=(a63+a66);
  a66=(a19*a30);
  a63=(a63+a66);
  a02=(a18*a02);
  a66=(a24*a02);
  a67=(a66*a01);
  a63=(a63-a67);
  a63=(a13*a63);
  a62=(a62-a63);
  a63=(a06*a02);
  a67=(a34*a02);
  a63=(a63+a67);
  a25=(a25*a36);
  a63=(a63+a25);
  a08=(a08*a36);
  a63=(a63+a08);
  a08=(a65*a36);
  a63=(a63+a08);
  a08=(a16*a36);
  a63=(a63+a08);
  a09=(a03*a09);
  a63=(a63+a09);
  a15=(a27*a15);
  a10=(a15*a10);
  a63=(a63+a10);
  a42=(a42*a36);
  a63=(a63-a42);
  a06=(a06*a36);
  a63=(a63-a06);
  a34=(a34*a36);
  a63=(a63-a34);
  a65=(a65*a02);
  a63=(a63-a65);
  a16=(a16*a02);
  a63=(a63-a16);
  a03=(a03*a04);
  a63=(a63-a03);
  a15=(a15*a07);
  a63=(a63-a15);
  a64=(a36*a64);
  a63=(a63-a64);
  a63=(a11*a63);
  a62=(a62-a63);
  a62=(a62/a14);
  if (res[0]!=0) res[0][1]=a62;
  a62=(a13/a14);
  a63=(a20*a35);
  a64=(a24*a63);
  a15=(a24*a38);
  a64=(a64+a15);
  a17=(a17*a44);
  a64=(a64+a17);
  a26=(a26*a20);
  a64=(a64+a26);
  a26=(a63*a19);
  a64=(a64+a26);
  a38=(a19*a38);
  a64=(a64+a38);
  a38=(a24*a40);
  a64=(a64-a38);
  a24=(a24*a41);
  a64=(a64-a24);
  a27=(a27*a32);
  a64=(a64-a27);
  a66=(a66*a21);
  a64=(a64-a66);
  a66=(a19*a40);
  a64=(a64-a66);
  a19=(a19*a41);
  a64=(a64-a19);
  a62=(a62*a64);
  if (res[0]!=0) res[0][2]=a62;
  a21=(a18*a21);
  a62=(a21*a48);
  a64=(a21*a49);
  a19=(a62+a64);
  a19=(a19+a56);
  a19=(a19+a58);
  a66=(a21*a43);
  a19=(a19-a66);
  a27=(a21*a47);
  a19=(a19-a27);
  a19=(a19-a05);
  a19=(a19-a46);
  a39=(a39*a19);
  a01=(a01*a18);
  a19=(a63*a01);
  a33=(a00*a33);
  a19=(a19+a33);
  a37=(a37*a31);
  a19=(a19+a37);
  a21=(a21*a30);
  a19=(a19-a21);
  a40=(a01*a40);
  a19=(a19-a40);
  a01=(a01*a41);
  a19=(a19-a01);
  a29=(a00*a29);
  a29=(a29*a31);
  a19=(a19+a29);
  a00=(a00*a36);
  a00=(a00*a28);
  a19=(a19-a00);
  a13=(a13*a19);
  a39=(a39+a13);
  a57=(a57+a59);
  a57=(a57+a60);
  a57=(a57+a61);
  a57=(a57-a50);
  a57=(a57-a53);
  a57=(a57-a54);
  a57=(a57-a55);
  a62=(a62*a35);
  a57=(a57+a62);
  a64=(a64*a35);
  a57=(a57+a64);
  a22=(a36*a22);
  a57=(a57+a22);
  a23=(a36*a23);
  a57=(a57+a23);
  a66=(a66*a35);
  a57=(a57-a66);
  a27=(a27*a35);
  a57=(a57-a27);
  a51=(a36*a51);
  a57=(a57-a51);
  a52=(a36*a52);
  a57=(a57-a52);
  a12=(a12*a57);
  a39=(a39+a12);
  a63=(a63*a18);
  a48=(a63*a48);
  a45=(a45+a48);
  a49=(a63*a49);
  a45=(a45+a49);
  a05=(a36*a05);
  a45=(a45+a05);
  a46=(a36*a46);
  a45=(a45+a46);
  a43=(a63*a43);
  a45=(a45-a43);
  a63=(a63*a47);
  a45=(a45-a63);
  a56=(a36*a56);
  a45=(a45-a56);
  a36=(a36*a58);
  a45=(a45-a36);
  a11=(a11*a45);
  a39=(a39+a11);
  a39=(a39/a14);
  if (res[1]!=0) res[1][0]=a39;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pressed_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pressed_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pressed_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void pressed_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pressed_A_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pressed_A_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pressed_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "loads";
    case 4: return "M_k";
    case 5: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T_pressed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pressed_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pressed_B:(geom[7],theta[2],angles[3],loads[3],M_k,T[3])->(N[3],T_pressed) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58;
  a00=arg[2]? arg[2][0] : 0;
  a01=cos(a00);
  a02=arg[5]? arg[5][0] : 0;
  a03=(a01*a02);
  a04=arg[2]? arg[2][2] : 0;
  a05=cos(a04);
  a06=arg[5]? arg[5][2] : 0;
  a07=(a05*a06);
  a08=(a03+a07);
  a09=arg[0]? arg[0][2] : 0;
  a10=arg[1]? arg[1][1] : 0;
  a11=arg[0]? arg[0][6] : 0;
  a11=(a10+a11);
  a12=sin(a11);
  a12=(a09*a12);
  a04=sin(a04);
  a13=arg[0]? arg[0][4] : 0;
  a14=(a04*a13);
  a15=arg[2]? arg[2][1] : 0;
  a16=cos(a15);
  a17=casadi_sq(a16);
  a17=(a16*a17);
  a18=(a14*a17);
  a19=(a12*a18);
  a20=(a16*a13);
  a15=sin(a15);
  a21=casadi_sq(a15);
  a22=(a04*a12);
  a23=(a21*a22);
  a24=(a20*a23);
  a19=(a19+a24);
  a11=cos(a11);
  a09=(a09*a11);
  a11=(a05*a09);
  a24=(a21*a11);
  a25=(a20*a24);
  a19=(a19+a25);
  a25=(a05*a13);
  a26=(a25*a17);
  a27=(a09*a26);
  a19=(a19+a27);
  a27=arg[0]? arg[0][1] : 0;
  a28=arg[1]? arg[1][0] : 0;
  a29=arg[0]? arg[0][5] : 0;
  a29=(a28+a29);
  a30=sin(a29);
  a30=(a27*a30);
  a31=(a30*a23);
  a19=(a19+a31);
  a31=(a30*a24);
  a19=(a19+a31);
  a31=casadi_sq(a16);
  a32=(a31*a22);
  a33=(a30*a32);
  a19=(a19+a33);
  a33=(a31*a11);
  a34=(a30*a33);
  a19=(a19+a34);
  a34=arg[0]? arg[0][3] : 0;
  a35=sin(a10);
  a35=(a34*a35);
  a36=(a35*a18);
  a19=(a19-a36);
  a10=cos(a10);
  a34=(a34*a10);
  a26=(a34*a26);
  a19=(a19-a26);
  a26=(a04*a35);
  a10=(a21*a26);
  a36=(a20*a10);
  a19=(a19-a36);
  a36=(a05*a34);
  a37=(a21*a36);
  a38=(a20*a37);
  a19=(a19-a38);
  a38=(a30*a10);
  a19=(a19-a38);
  a38=(a30*a37);
  a19=(a19-a38);
  a38=(a26*a31);
  a39=(a30*a38);
  a19=(a19-a39);
  a39=(a36*a31);
  a40=(a30*a39);
  a19=(a19-a40);
  a19=(a08*a19);
  a40=cos(a28);
  a41=arg[0]? arg[0][0] : 0;
  a42=(a40*a41);
  a00=sin(a00);
  a43=(a00*a13);
  a44=(a42-a43);
  a02=(a00*a02);
  a45=(a44*a02);
  a28=sin(a28);
  a28=(a41*a28);
  a46=(a01*a13);
  a47=(a28+a46);
  a03=(a47*a03);
  a48=arg[4]? arg[4][0] : 0;
  a49=(a03+a48);
  a49=(a45-a49);
  a50=arg[3]? arg[3][1] : 0;
  a40=(a40*a50);
  a40=(a40*a41);
  a49=(a49+a40);
  a29=cos(a29);
  a40=(a29*a50);
  a40=(a40*a27);
  a49=(a49+a40);
  a40=(a23+a24);
  a40=(a40+a32);
  a40=(a40+a33);
  a40=(a40-a10);
  a40=(a40-a37);
  a40=(a40-a38);
  a40=(a40-a39);
  a49=(a49*a40);
  a19=(a19+a49);
  a49=(a25+a12);
  a49=(a49-a35);
  a07=(a49*a07);
  a07=(a07-a48);
  a40=arg[3]? arg[3][0] : 0;
  a41=(a34*a40);
  a07=(a07+a41);
  a41=(a34+a14);
  a41=(a41-a09);
  a06=(a04*a06);
  a51=(a41*a06);
  a07=(a07+a51);
  a51=arg[3]? arg[3][2] : 0;
  a51=(a40*a51);
  a07=(a07-a51);
  a51=(a09-a34);
  a51=(a50*a51);
  a07=(a07-a51);
  a51=casadi_sq(a15);
  a51=(a15*a51);
  a52=(a25*a51);
  a18=(a18-a52);
  a53=(a20*a21);
  a54=(a04*a53);
  a18=(a18+a54);
  a54=(a04*a30);
  a55=(a21*a54);
  a18=(a18+a55);
  a29=(a29*a27);
  a27=(a05*a29);
  a55=(a21*a27);
  a18=(a18+a55);
  a55=(a31*a54);
  a18=(a18+a55);
  a55=(a31*a27);
  a18=(a18+a55);
  a13=(a15*a13);
  a55=(a31*a13);
  a56=(a05*a55);
  a18=(a18-a56);
  a18=(a07*a18);
  a19=(a19-a18);
  a02=(a02+a06);
  a02=(a02+a40);
  a40=3.;
  a40=(a40*a50);
  a02=(a02+a40);
  a40=(a14*a51);
  a06=(a35*a40);
  a18=(a34*a52);
  a06=(a06+a18);
  a18=(a38*a13);
  a06=(a06+a18);
  a18=(a39*a13);
  a06=(a06+a18);
  a23=(a23*a29);
  a06=(a06+a23);
  a24=(a24*a29);
  a06=(a06+a24);
  a24=(a32*a29);
  a06=(a06+a24);
  a24=(a33*a29);
  a06=(a06+a24);
  a40=(a12*a40);
  a06=(a06-a40);
  a52=(a09*a52);
  a06=(a06-a52);
  a10=(a10*a29);
  a06=(a06-a10);
  a37=(a37*a29);
  a06=(a06-a37);
  a38=(a38*a29);
  a06=(a06-a38);
  a39=(a39*a29);
  a06=(a06-a39);
  a32=(a32*a13);
  a06=(a06-a32);
  a33=(a33*a13);
  a06=(a06-a33);
  a06=(a02*a06);
  a19=(a19-a06);
  a06=(a16*a01);
  a44=(a01*a44);
  a47=(a00*a47);
  a44=(a44+a47);
  a47=(a05*a44);
  a47=(a06-a47);
  a33=(a16*a47);
  a49=(a04*a49);
  a41=(a05*a41);
  a49=(a49-a41);
  a41=(a49*a44);
  a32=(a15*a41);
  a33=(a33-a32);
  a20=(a20+a30);
  a32=(a15*a20);
  a13=(a29-a13);
  a39=(a16*a13);
  a32=(a32+a39);
  a39=(a32*a05);
  a38=(a01*a39);
  a33=(a33-a38);
  a33=(a15*a33);
  a20=(a16*a20);
  a13=(a15*a13);
  a20=(a20-a13);
  a13=(a49*a20);
  a39=(a39-a13);
  a13=(a15*a01);
  a44=(a04*a44);
  a44=(a13-a44);
  a39=(a39*a44);
  a33=(a33+a39);
  a39=(a15*a47);
  a44=(a16*a41);
  a39=(a39+a44);
  a44=(a32*a04);
  a44=(a44*a01);
  a39=(a39-a44);
  a39=(a16*a39);
  a33=(a33-a39);
  a47=(a32*a47);
  a41=(a20*a41);
  a47=(a47+a41);
  a47=(a04*a47);
  a33=(a33-a47);
  a47=(a32*a49);
  a47=(a47*a06);
  a33=(a33+a47);
  a49=(a49*a00);
  a32=(a15*a32);
  a20=(a16*a20);
  a32=(a32+a20);
  a49=(a49*a32);
  a33=(a33+a49);
  a19=(a19/a33);
  a19=(-a19);
  if (res[0]!=0) res[0][0]=a19;
  a19=(a11*a13);
  a49=(a19*a42);
  a32=(a22*a13);
  a20=(a32*a42);
  a49=(a49+a20);
  a28=(a00*a28);
  a20=(a15*a28);
  a47=(a22*a20);
  a49=(a49+a47);
  a47=(a11*a20);
  a49=(a49+a47);
  a47=(a26*a13);
  a41=(a47*a42);
  a49=(a49-a41);
  a41=(a36*a13);
  a39=(a42*a41);
  a49=(a49-a39);
  a39=(a26*a20);
  a49=(a49-a39);
  a39=(a36*a20);
  a49=(a49-a39);
  a39=(a47*a29);
  a39=(a49+a39);
  a44=(a14*a01);
  a38=(a21*a44);
  a37=(a12*a38);
  a39=(a39+a37);
  a44=(a31*a44);
  a37=(a12*a44);
  a39=(a39+a37);
  a37=(a06*a22);
  a10=(a30*a37);
  a39=(a39+a10);
  a10=(a06*a11);
  a52=(a30*a10);
  a39=(a39+a52);
  a52=(a25*a01);
  a40=(a09*a52);
  a24=(a21*a40);
  a39=(a39+a24);
  a40=(a31*a40);
  a39=(a39+a40);
  a40=(a29*a41);
  a39=(a39+a40);
  a40=(a19*a29);
  a39=(a39-a40);
  a40=(a32*a29);
  a39=(a39-a40);
  a40=(a35*a38);
  a39=(a39-a40);
  a40=(a35*a44);
  a39=(a39-a40);
  a40=(a06*a26);
  a24=(a30*a40);
  a39=(a39-a24);
  a24=(a06*a36);
  a23=(a30*a24);
  a39=(a39-a23);
  a52=(a34*a52);
  a23=(a21*a52);
  a39=(a39-a23);
  a52=(a31*a52);
  a39=(a39-a52);
  a39=(a08*a39);
  a52=(a42*a50);
  a48=(a48+a03);
  a52=(a52-a48);
  a52=(a52+a45);
  a50=(a29*a50);
  a52=(a52+a50);
  a50=(a15*a00);
  a45=(a22*a50);
  a48=(a11*a50);
  a03=(a45+a48);
  a03=(a03+a37);
  a03=(a03+a10);
  a23=(a26*a50);
  a03=(a03-a23);
  a18=(a36*a50);
  a03=(a03-a18);
  a03=(a03-a40);
  a03=(a03-a24);
  a03=(a52*a03);
  a39=(a39+a03);
  a38=(a38+a44);
  a25=(a25*a00);
  a44=(a21*a25);
  a38=(a38-a44);
  a25=(a31*a25);
  a38=(a38-a25);
  a03=(a04*a20);
  a38=(a38+a03);
  a03=(a06*a54);
  a38=(a38+a03);
  a03=(a05*a42);
  a56=(a06*a03);
  a38=(a38+a56);
  a56=(a04*a13);
  a57=(a42*a56);
  a38=(a38+a57);
  a50=(a27*a50);
  a38=(a38+a50);
  a50=(a16*a05);
  a57=(a28*a50);
  a38=(a38+a57);
  a56=(a29*a56);
  a38=(a38-a56);
  a56=(a00*a30);
  a50=(a50*a56);
  a38=(a38-a50);
  a38=(a07*a38);
  a39=(a39-a38);
  a38=(a16*a28);
  a50=(a38*a22);
  a57=(a38*a11);
  a50=(a50+a57);
  a57=(a42*a37);
  a50=(a50+a57);
  a57=(a42*a10);
  a50=(a50+a57);
  a57=(a38*a26);
  a50=(a50-a57);
  a57=(a38*a36);
  a50=(a50-a57);
  a57=(a42*a40);
  a50=(a50-a57);
  a57=(a42*a24);
  a50=(a50-a57);
  a14=(a14*a00);
  a35=(a14*a35);
  a57=(a35*a21);
  a57=(a50+a57);
  a35=(a35*a31);
  a57=(a57+a35);
  a35=(a16*a56);
  a58=(a35*a26);
  a57=(a57+a58);
  a58=(a35*a36);
  a57=(a57+a58);
  a58=(a34*a44);
  a57=(a57+a58);
  a34=(a34*a25);
  a57=(a57+a34);
  a45=(a45*a29);
  a57=(a57+a45);
  a48=(a29*a48);
  a57=(a57+a48);
  a14=(a14*a12);
  a12=(a14*a21);
  a57=(a57-a12);
  a14=(a14*a31);
  a57=(a57-a14);
  a14=(a35*a22);
  a57=(a57-a14);
  a35=(a35*a11);
  a57=(a57-a35);
  a44=(a09*a44);
  a57=(a57-a44);
  a09=(a09*a25);
  a57=(a57-a09);
  a23=(a23*a29);
  a57=(a57-a23);
  a18=(a18*a29);
  a57=(a57-a18);
  a57=(a02*a57);
  a39=(a39-a57);
  a39=(a39/a33);
  if (res[0]!=0) res[0][1]=a39;
  a39=(a07/a33);
  a57=(a01*a42);
  a55=(a01*a55);
  a57=(a57+a55);
  a46=(a46*a51);
  a57=(a57+a46);
  a46=(a21*a28);
  a57=(a57+a46);
  a28=(a31*a28);
  a57=(a57+a28);
  a01=(a01*a29);
  a28=(a01*a21);
  a57=(a57-a28);
  a01=(a01*a31);
  a57=(a57-a01);
  a53=(a00*a53);
  a57=(a57-a53);
  a43=(a43*a17);
  a57=(a57-a43);
  a21=(a21*a56);
  a57=(a57-a21);
  a31=(a31*a56);
  a57=(a57-a31);
  a39=(a39*a57);
  if (res[0]!=0) res[0][2]=a39;
  a06=(a04*a06);
  a39=(a06*a29);
  a20=(a05*a20);
  a39=(a39+a20);
  a54=(a54*a13);
  a39=(a39+a54);
  a13=(a13*a03);
  a39=(a39+a13);
  a38=(a38*a04);
  a39=(a39-a38);
  a16=(a16*a00);
  a27=(a16*a27);
  a39=(a39-a27);
  a06=(a06*a42);
  a39=(a39-a06);
  a15=(a15*a56);
  a05=(a15*a05);
  a39=(a39-a05);
  a07=(a07*a39);
  a39=(a47*a30);
  a50=(a50+a39);
  a39=(a30*a41);
  a50=(a50+a39);
  a40=(a40*a29);
  a50=(a50+a40);
  a24=(a24*a29);
  a50=(a50+a24);
  a24=(a19*a30);
  a50=(a50-a24);
  a30=(a32*a30);
  a50=(a50-a30);
  a37=(a29*a37);
  a50=(a50-a37);
  a10=(a29*a10);
  a50=(a50-a10);
  a08=(a08*a50);
  a07=(a07+a08);
  a08=(a16*a26);
  a50=(a08*a29);
  a49=(a49+a50);
  a50=(a16*a36);
  a10=(a50*a29);
  a49=(a49+a10);
  a26=(a15*a26);
  a49=(a49+a26);
  a36=(a15*a36);
  a49=(a49+a36);
  a36=(a16*a22);
  a26=(a36*a29);
  a49=(a49-a26);
  a16=(a16*a11);
  a29=(a16*a29);
  a49=(a49-a29);
  a22=(a15*a22);
  a49=(a49-a22);
  a15=(a15*a11);
  a49=(a49-a15);
  a02=(a02*a49);
  a07=(a07+a02);
  a47=(a47+a36);
  a47=(a47+a16);
  a47=(a47+a41);
  a47=(a47-a19);
  a47=(a47-a32);
  a47=(a47-a08);
  a47=(a47-a50);
  a52=(a52*a47);
  a07=(a07+a52);
  a07=(a07/a33);
  if (res[1]!=0) res[1][0]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pressed_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pressed_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pressed_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void pressed_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pressed_B_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pressed_B_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pressed_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "loads";
    case 4: return "M_k";
    case 5: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T_pressed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pressed_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pressed_C:(geom[7],theta[2],angles[3],loads[3],M_k,T[3])->(N[3],T_pressed) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64;
  a00=arg[2]? arg[2][0] : 0;
  a01=sin(a00);
  a02=arg[5]? arg[5][0] : 0;
  a03=(a01*a02);
  a04=arg[1]? arg[1][0] : 0;
  a05=cos(a04);
  a06=arg[0]? arg[0][0] : 0;
  a07=(a05*a06);
  a08=arg[0]? arg[0][4] : 0;
  a09=(a01*a08);
  a10=(a07-a09);
  a11=(a03*a10);
  a00=cos(a00);
  a02=(a00*a02);
  a12=sin(a04);
  a13=(a12*a06);
  a14=(a00*a08);
  a15=(a13+a14);
  a16=(a02*a15);
  a17=arg[2]? arg[2][1] : 0;
  a18=cos(a17);
  a19=arg[5]? arg[5][1] : 0;
  a20=(a18*a19);
  a21=(a18*a08);
  a22=arg[0]? arg[0][5] : 0;
  a04=(a04+a22);
  a22=sin(a04);
  a23=arg[0]? arg[0][1] : 0;
  a24=(a22*a23);
  a25=(a21+a24);
  a26=(a20*a25);
  a27=(a16+a26);
  a28=arg[4]? arg[4][0] : 0;
  a27=(a27+a28);
  a27=(a11-a27);
  a17=sin(a17);
  a19=(a17*a19);
  a04=cos(a04);
  a29=(a04*a23);
  a30=(a17*a08);
  a31=(a29-a30);
  a32=(a19*a31);
  a27=(a27+a32);
  a33=arg[3]? arg[3][1] : 0;
  a34=(a04*a33);
  a34=(a34*a23);
  a27=(a27+a34);
  a34=(a05*a33);
  a34=(a34*a06);
  a27=(a27+a34);
  a34=arg[2]? arg[2][2] : 0;
  a35=cos(a34);
  a36=casadi_sq(a35);
  a36=(a35*a36);
  a37=(a36*a30);
  a34=sin(a34);
  a38=casadi_sq(a34);
  a39=(a30*a38);
  a40=(a35*a39);
  a41=(a37+a40);
  a42=casadi_sq(a34);
  a42=(a34*a42);
  a43=(a21*a42);
  a41=(a41-a43);
  a44=casadi_sq(a35);
  a45=(a44*a21);
  a46=(a45*a34);
  a41=(a41-a46);
  a47=arg[0]? arg[0][2] : 0;
  a48=arg[1]? arg[1][1] : 0;
  a49=arg[0]? arg[0][6] : 0;
  a49=(a48+a49);
  a50=sin(a49);
  a50=(a47*a50);
  a51=(a50*a17);
  a52=(a44*a51);
  a41=(a41+a52);
  a49=cos(a49);
  a47=(a47*a49);
  a49=(a18*a47);
  a52=(a44*a49);
  a41=(a41+a52);
  a52=(a51*a38);
  a41=(a41+a52);
  a52=(a38*a49);
  a41=(a41+a52);
  a52=sin(a48);
  a53=arg[0]? arg[0][3] : 0;
  a54=(a52*a53);
  a55=(a54*a17);
  a56=(a44*a55);
  a41=(a41-a56);
  a48=cos(a48);
  a56=(a48*a53);
  a57=(a56*a18);
  a58=(a44*a57);
  a41=(a41-a58);
  a58=(a55*a38);
  a41=(a41-a58);
  a58=(a57*a38);
  a41=(a41-a58);
  a27=(a27*a41);
  a02=(a02+a20);
  a20=(a02*a23);
  a41=(a17*a22);
  a58=(a41*a38);
  a59=(a58*a50);
  a60=(a41*a44);
  a61=(a60*a50);
  a59=(a59+a61);
  a61=(a04*a18);
  a62=(a61*a38);
  a63=(a62*a50);
  a59=(a59+a63);
  a61=(a44*a61);
  a63=(a61*a50);
  a59=(a59+a63);
  a63=(a04*a21);
  a64=(a36*a63);
  a59=(a59+a64);
  a37=(a37*a22);
  a59=(a59+a37);
  a40=(a40*a22);
  a59=(a59+a40);
  a40=(a58*a54);
  a59=(a59-a40);
  a40=(a60*a54);
  a59=(a59-a40);
  a40=(a62*a54);
  a59=(a59-a40);
  a40=(a61*a54);
  a59=(a59-a40);
  a63=(a35*a63);
  a63=(a63*a38);
  a59=(a59+a63);
  a20=(a20*a59);
  a27=(a27+a20);
  a03=(a03+a19);
  a19=arg[3]? arg[3][0] : 0;
  a03=(a03+a19);
  a20=3.;
  a20=(a20*a33);
  a03=(a03+a20);
  a20=(a03*a23);
  a59=(a56*a58);
  a63=(a56*a60);
  a59=(a59+a63);
  a63=(a56*a62);
  a59=(a59+a63);
  a63=(a56*a61);
  a59=(a59+a63);
  a43=(a04*a43);
  a59=(a59+a43);
  a04=(a04*a46);
  a59=(a59+a04);
  a22=(a30*a22);
  a04=(a42*a22);
  a59=(a59+a04);
  a58=(a58*a47);
  a59=(a59-a58);
  a60=(a60*a47);
  a59=(a59-a60);
  a60=(a62*a47);
  a59=(a59-a60);
  a60=(a61*a47);
  a59=(a59-a60);
  a22=(a44*a22);
  a22=(a22*a34);
  a59=(a59+a22);
  a20=(a20*a59);
  a27=(a27+a20);
  a20=arg[3]? arg[3][2] : 0;
  a20=(a19*a20);
  a20=(a28+a20);
  a59=(a47-a56);
  a59=(a33*a59);
  a20=(a20+a59);
  a48=(a48*a19);
  a48=(a48*a53);
  a20=(a20-a48);
  a23=(a20*a23);
  a41=(a41+a62);
  a41=(a41+a61);
  a23=(a23*a41);
  a27=(a27+a23);
  a23=(a18*a00);
  a10=(a00*a10);
  a15=(a01*a15);
  a10=(a10+a15);
  a15=(a35*a10);
  a41=(a23-a15);
  a61=(a18*a41);
  a31=(a18*a31);
  a25=(a25*a17);
  a31=(a31+a25);
  a25=(a35*a31);
  a62=(a00*a25);
  a61=(a61-a62);
  a62=(a34*a10);
  a48=(a35*a08);
  a19=(a50+a48);
  a52=(a52*a53);
  a19=(a19-a52);
  a52=(a34*a19);
  a08=(a34*a08);
  a53=(a56+a08);
  a53=(a53-a47);
  a59=(a35*a53);
  a52=(a52-a59);
  a59=(a62*a52);
  a61=(a61-a59);
  a61=(a17*a61);
  a53=(a34*a53);
  a59=(a35*a19);
  a59=(a53+a59);
  a59=(a18*a59);
  a25=(a25-a59);
  a59=(a00*a17);
  a62=(a59-a62);
  a25=(a25*a62);
  a61=(a61+a25);
  a19=(a35*a19);
  a53=(a53+a19);
  a19=(a18-a53);
  a15=(a15*a52);
  a25=(a41*a17);
  a15=(a15+a25);
  a25=(a00*a34);
  a25=(a25*a31);
  a15=(a15-a25);
  a19=(a19*a15);
  a61=(a61-a19);
  a19=(a35*a52);
  a15=(a00*a31);
  a10=(a10*a53);
  a15=(a15-a10);
  a19=(a19*a15);
  a61=(a61+a19);
  a19=(a01*a31);
  a53=(a35*a53);
  a52=(a34*a52);
  a53=(a53+a52);
  a19=(a19*a53);
  a61=(a61+a19);
  a31=(a34*a31);
  a31=(a31*a41);
  a61=(a61-a31);
  a27=(a27/a61);
  a27=(-a27);
  if (res[0]!=0) res[0][0]=a27;
  a16=(a16+a26);
  a16=(a16+a28);
  a11=(a11-a16);
  a11=(a11+a32);
  a32=(a07*a33);
  a11=(a11+a32);
  a33=(a29*a33);
  a11=(a11+a33);
  a33=(a36*a09);
  a32=(a42*a14);
  a16=(a33-a32);
  a28=(a50*a01);
  a26=(a44*a28);
  a16=(a16+a26);
  a26=(a00*a47);
  a27=(a44*a26);
  a16=(a16+a27);
  a27=(a38*a28);
  a16=(a16+a27);
  a26=(a38*a26);
  a16=(a16+a26);
  a26=(a01*a38);
  a27=(a48*a26);
  a16=(a16+a27);
  a27=(a54*a01);
  a31=(a44*a27);
  a16=(a16-a31);
  a31=(a56*a00);
  a41=(a44*a31);
  a16=(a16-a41);
  a41=(a54*a26);
  a16=(a16-a41);
  a31=(a38*a31);
  a16=(a16-a31);
  a31=(a44*a00);
  a41=(a08*a31);
  a16=(a16-a41);
  a16=(a11*a16);
  a41=(a02*a06);
  a19=(a01*a12);
  a53=(a38*a19);
  a52=(a50*a53);
  a19=(a44*a19);
  a15=(a50*a19);
  a52=(a52+a15);
  a15=(a00*a05);
  a10=(a38*a15);
  a25=(a50*a10);
  a52=(a52+a25);
  a15=(a44*a15);
  a25=(a50*a15);
  a52=(a52+a25);
  a33=(a12*a33);
  a52=(a52+a33);
  a33=(a48*a53);
  a52=(a52+a33);
  a48=(a48*a10);
  a52=(a52+a48);
  a48=(a54*a53);
  a52=(a52-a48);
  a48=(a54*a19);
  a52=(a52-a48);
  a48=(a54*a10);
  a52=(a52-a48);
  a48=(a54*a15);
  a52=(a52-a48);
  a36=(a36*a05);
  a36=(a36*a14);
  a52=(a52+a36);
  a41=(a41*a52);
  a16=(a16+a41);
  a41=(a03*a06);
  a52=(a56*a53);
  a36=(a56*a19);
  a52=(a52+a36);
  a36=(a56*a10);
  a52=(a52+a36);
  a36=(a56*a15);
  a52=(a52+a36);
  a05=(a05*a32);
  a52=(a52+a05);
  a05=(a08*a19);
  a52=(a52+a05);
  a08=(a08*a15);
  a52=(a52+a08);
  a08=(a47*a53);
  a52=(a52-a08);
  a08=(a47*a19);
  a52=(a52-a08);
  a08=(a47*a10);
  a52=(a52-a08);
  a08=(a47*a15);
  a52=(a52-a08);
  a42=(a42*a12);
  a42=(a42*a09);
  a52=(a52+a42);
  a41=(a41*a52);
  a16=(a16+a41);
  a06=(a20*a06);
  a53=(a53+a19);
  a53=(a53+a10);
  a53=(a53+a15);
  a06=(a06*a53);
  a16=(a16+a06);
  a16=(a16/a61);
  if (res[0]!=0) res[0][1]=a16;
  a16=(a34*a23);
  a06=(a16*a29);
  a53=(a56*a06);
  a23=(a35*a23);
  a15=(a07*a23);
  a10=(a15*a54);
  a53=(a53+a10);
  a23=(a29*a23);
  a10=(a23*a50);
  a53=(a53+a10);
  a10=(a00*a39);
  a19=(a10*a24);
  a53=(a53+a19);
  a31=(a30*a31);
  a19=(a31*a24);
  a53=(a53+a19);
  a19=(a35*a18);
  a41=(a27*a19);
  a52=(a41*a13);
  a53=(a53+a52);
  a52=(a34*a59);
  a42=(a56*a52);
  a09=(a42*a24);
  a53=(a53+a09);
  a09=(a01*a34);
  a12=(a49*a09);
  a08=(a12*a13);
  a53=(a53+a08);
  a59=(a35*a59);
  a08=(a59*a50);
  a05=(a08*a24);
  a53=(a53+a05);
  a38=(a21*a38);
  a05=(a00*a29);
  a32=(a38*a05);
  a53=(a53+a32);
  a16=(a16*a07);
  a32=(a16*a47);
  a53=(a53+a32);
  a05=(a05*a45);
  a53=(a53+a05);
  a05=(a56*a16);
  a53=(a53-a05);
  a05=(a15*a50);
  a53=(a53-a05);
  a05=(a23*a54);
  a53=(a53-a05);
  a21=(a21*a26);
  a26=(a21*a13);
  a53=(a53-a26);
  a26=(a01*a45);
  a05=(a26*a13);
  a53=(a53-a05);
  a05=(a57*a09);
  a32=(a05*a13);
  a53=(a53-a32);
  a32=(a59*a54);
  a36=(a32*a24);
  a53=(a53-a36);
  a36=(a28*a19);
  a14=(a36*a13);
  a53=(a53-a14);
  a14=(a47*a52);
  a48=(a14*a24);
  a53=(a53-a48);
  a00=(a00*a07);
  a38=(a38*a00);
  a53=(a53-a38);
  a00=(a00*a45);
  a53=(a53-a00);
  a00=(a06*a47);
  a53=(a53-a00);
  a53=(a02*a53);
  a00=(a17*a09);
  a45=(a24*a00);
  a38=(a56*a45);
  a48=(a21*a29);
  a38=(a38+a48);
  a48=(a26*a29);
  a38=(a38+a48);
  a48=(a05*a29);
  a38=(a38+a48);
  a48=(a32*a07);
  a38=(a38+a48);
  a48=(a36*a29);
  a38=(a38+a48);
  a48=(a14*a07);
  a38=(a38+a48);
  a48=(a01*a13);
  a33=(a35*a48);
  a25=(a33*a55);
  a38=(a38+a25);
  a44=(a44*a30);
  a30=(a01*a24);
  a25=(a44*a30);
  a38=(a38+a25);
  a30=(a30*a39);
  a38=(a38+a30);
  a35=(a35*a01);
  a30=(a35*a24);
  a25=(a30*a51);
  a38=(a38+a25);
  a00=(a13*a00);
  a25=(a47*a00);
  a38=(a38+a25);
  a25=(a56*a00);
  a38=(a38-a25);
  a25=(a45*a47);
  a38=(a38-a25);
  a25=(a10*a07);
  a38=(a38-a25);
  a25=(a31*a07);
  a38=(a38-a25);
  a25=(a41*a29);
  a38=(a38-a25);
  a25=(a42*a07);
  a38=(a38-a25);
  a25=(a12*a29);
  a38=(a38-a25);
  a25=(a08*a07);
  a38=(a38-a25);
  a25=(a33*a51);
  a38=(a38-a25);
  a44=(a44*a48);
  a38=(a38-a44);
  a44=(a30*a55);
  a38=(a38-a44);
  a39=(a39*a48);
  a38=(a38-a39);
  a38=(a03*a38);
  a53=(a53+a38);
  a10=(a10+a31);
  a10=(a10+a41);
  a10=(a10+a42);
  a10=(a10+a12);
  a10=(a10+a08);
  a10=(a10-a21);
  a10=(a10-a26);
  a10=(a10-a05);
  a10=(a10-a32);
  a10=(a10-a36);
  a10=(a10-a14);
  a10=(a11*a10);
  a53=(a53+a10);
  a00=(a15+a00);
  a10=(a07*a52);
  a00=(a00+a10);
  a00=(a00-a45);
  a45=(a59*a24);
  a00=(a00-a45);
  a00=(a00-a23);
  a48=(a19*a48);
  a00=(a00+a48);
  a48=(a18*a09);
  a14=(a48*a29);
  a00=(a00-a14);
  a00=(a20*a00);
  a53=(a53-a00);
  a53=(a53/a61);
  if (res[0]!=0) res[0][2]=a53;
  a53=(a56*a45);
  a00=(a56*a23);
  a53=(a53+a00);
  a00=(a15*a47);
  a53=(a53+a00);
  a00=(a16*a50);
  a53=(a53+a00);
  a00=(a06*a54);
  a53=(a53+a00);
  a00=(a33*a49);
  a53=(a53+a00);
  a00=(a54*a52);
  a14=(a00*a24);
  a53=(a53+a14);
  a18=(a18*a34);
  a28=(a18*a28);
  a34=(a28*a13);
  a53=(a53+a34);
  a15=(a56*a15);
  a53=(a53-a15);
  a45=(a45*a47);
  a53=(a53-a45);
  a23=(a23*a47);
  a53=(a53-a23);
  a23=(a16*a54);
  a53=(a53-a23);
  a23=(a06*a50);
  a53=(a53-a23);
  a23=(a33*a57);
  a53=(a53-a23);
  a18=(a18*a27);
  a27=(a18*a13);
  a53=(a53-a27);
  a27=(a50*a52);
  a23=(a27*a24);
  a53=(a53-a23);
  a02=(a02*a53);
  a30=(a30*a17);
  a53=(a56*a30);
  a33=(a33*a17);
  a17=(a33*a47);
  a53=(a53+a17);
  a17=(a18*a29);
  a53=(a53+a17);
  a57=(a35*a57);
  a17=(a57*a29);
  a53=(a53+a17);
  a17=(a59*a47);
  a23=(a17*a07);
  a53=(a53+a23);
  a23=(a13*a09);
  a45=(a23*a51);
  a53=(a53+a45);
  a09=(a24*a09);
  a45=(a09*a55);
  a53=(a53+a45);
  a50=(a50*a10);
  a53=(a53+a50);
  a50=(a56*a33);
  a53=(a53-a50);
  a47=(a30*a47);
  a53=(a53-a47);
  a56=(a56*a59);
  a47=(a56*a07);
  a53=(a53-a47);
  a47=(a28*a29);
  a53=(a53-a47);
  a35=(a35*a49);
  a49=(a35*a29);
  a53=(a53-a49);
  a23=(a23*a55);
  a53=(a53-a23);
  a09=(a09*a51);
  a53=(a53-a09);
  a54=(a54*a10);
  a53=(a53-a54);
  a03=(a03*a53);
  a02=(a02+a03);
  a00=(a00+a56);
  a00=(a00+a28);
  a00=(a00+a35);
  a00=(a00-a18);
  a00=(a00-a57);
  a00=(a00-a27);
  a00=(a00-a17);
  a11=(a11*a00);
  a02=(a02+a11);
  a06=(a06+a33);
  a06=(a06-a16);
  a06=(a06-a30);
  a59=(a59*a07);
  a06=(a06+a59);
  a24=(a24*a52);
  a06=(a06+a24);
  a48=(a48*a13);
  a06=(a06-a48);
  a01=(a01*a29);
  a01=(a01*a19);
  a06=(a06-a01);
  a20=(a20*a06);
  a02=(a02-a20);
  a02=(a02/a61);
  if (res[1]!=0) res[1][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pressed_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pressed_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pressed_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void pressed_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pressed_C_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pressed_C_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pressed_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "loads";
    case 4: return "M_k";
    case 5: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T_pressed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pressed_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* equilibrium:(geom[7],theta[2],angles[3],lam,loads[3],M_k)->(M[24],b[4]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=arg[2]? arg[2][0] : 0;
  a01=sin(a00);
  a02=(-a01);
  if (res[0]!=0) res[0][0]=a02;
  a00=cos(a00);
  if (res[0]!=0) res[0][1]=a00;
  a03=arg[3]? arg[3][0] : 0;
  a04=arg[0]? arg[0][4] : 0;
  a03=(a03*a04);
  a04=(a00*a03);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[1]? arg[1][0] : 0;
  a07=sin(a06);
  a07=(a05*a07);
  a04=(a04+a07);
  a07=(a01*a04);
  a08=cos(a06);
  a05=(a05*a08);
  a08=(a01*a03);
  a08=(a05-a08);
  a09=(a00*a08);
  a07=(a07+a09);
  a07=(-a07);
  if (res[0]!=0) res[0][2]=a07;
  a07=0.;
  if (res[0]!=0) res[0][3]=a07;
  a09=arg[2]? arg[2][1] : 0;
  a10=sin(a09);
  a11=(-a10);
  if (res[0]!=0) res[0][4]=a11;
  a09=cos(a09);
  if (res[0]!=0) res[0][5]=a09;
  a12=(a03*a09);
  a13=arg[0]? arg[0][1] : 0;
  a14=arg[0]? arg[0][5] : 0;
  a06=(a06+a14);
  a14=sin(a06);
  a14=(a13*a14);
  a12=(a12+a14);
  a14=(a12*a10);
  a06=cos(a06);
  a13=(a13*a06);
  a06=(a03*a10);
  a06=(a13-a06);
  a15=(a06*a09);
  a14=(a14+a15);
  a14=(-a14);
  if (res[0]!=0) res[0][6]=a14;
  if (res[0]!=0) res[0][7]=a07;
  a14=arg[2]? arg[2][2] : 0;
  a15=sin(a14);
  a16=(-a15);
  if (res[0]!=0) res[0][8]=a16;
  a14=cos(a14);
  if (res[0]!=0) res[0][9]=a14;
  if (res[0]!=0) res[0][10]=a07;
  a17=arg[1]? arg[1][1] : 0;
  a18=cos(a17);
  a19=arg[0]? arg[0][3] : 0;
  a20=(a18*a19);
  a21=arg[0]? arg[0][2] : 0;
  a22=arg[0]? arg[0][6] : 0;
  a22=(a17+a22);
  a23=cos(a22);
  a23=(a21*a23);
  a24=(a20-a23);
  a25=(a15*a03);
  a24=(a24+a25);
  a25=(a14*a24);
  a03=(a14*a03);
  a22=sin(a22);
  a21=(a21*a22);
  a03=(a03+a21);
  a17=sin(a17);
  a17=(a19*a17);
  a03=(a03-a17);
  a17=(a15*a03);
  a25=(a25-a17);
  if (res[0]!=0) res[0][11]=a25;
  a25=(-a00);
  if (res[0]!=0) res[0][12]=a25;
  if (res[0]!=0) res[0][13]=a02;
  a01=(a01*a08);
  a00=(a00*a04);
  a01=(a01-a00);
  if (res[0]!=0) res[0][14]=a01;
  if (res[0]!=0) res[0][15]=a07;
  a01=(-a09);
  if (res[0]!=0) res[0][16]=a01;
  if (res[0]!=0) res[0][17]=a11;
  a06=(a06*a10);
  a12=(a12*a09);
  a06=(a06-a12);
  if (res[0]!=0) res[0][18]=a06;
  if (res[0]!=0) res[0][19]=a07;
  a06=(-a14);
  if (res[0]!=0) res[0][20]=a06;
  if (res[0]!=0) res[0][21]=a16;
  if (res[0]!=0) res[0][22]=a07;
  a15=(a15*a24);
  a14=(a14*a03);
  a15=(a15+a14);
  a15=(-a15);
  if (res[0]!=0) res[0][23]=a15;
  if (res[1]!=0) res[1][0]=a07;
  a07=arg[4]? arg[4][0] : 0;
  a15=3.;
  a14=arg[4]? arg[4][1] : 0;
  a15=(a15*a14);
  a15=(a07+a15);
  if (res[1]!=0) res[1][1]=a15;
  a15=arg[5]? arg[5][0] : 0;
  a13=(a13*a14);
  a13=(a15-a13);
  a05=(a05*a14);
  a13=(a13-a05);
  if (res[1]!=0) res[1][2]=a13;
  a18=(a18*a07);
  a18=(a18*a19);
  a19=arg[4]? arg[4][2] : 0;
  a07=(a07*a19);
  a15=(a15+a07);
  a23=(a23-a20);
  a14=(a14*a23);
  a15=(a15+a14);
  a18=(a18-a15);
  if (res[1]!=0) res[1][3]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int equilibrium(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int equilibrium_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void equilibrium_release(int mem) {
}

CASADI_SYMBOL_EXPORT void equilibrium_incref(void) {
}

CASADI_SYMBOL_EXPORT void equilibrium_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int equilibrium_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int equilibrium_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real equilibrium_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* equilibrium_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "lam";
    case 4: return "loads";
    case 5: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* equilibrium_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M";
    case 1: return "b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* equilibrium_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s1;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* equilibrium_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int equilibrium_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int equilibrium_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* spring_moment:(spring[3],dpsi)->(M_k) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=0.;
  a1=arg[0]? arg[0][2] : 0;
  a1=(a0<a1);
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][0] : 0;
  a4=arg[0]? arg[0][1] : 0;
  a3=(a3*a4);
  a2=(a2+a3);
  a0=casadi_fmax(a0,a2);
  a0=(a1?a0:0);
  a1=(!a1);
  a1=(a1?a2:0);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int spring_moment(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int spring_moment_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void spring_moment_release(int mem) {
}

CASADI_SYMBOL_EXPORT void spring_moment_incref(void) {
}

CASADI_SYMBOL_EXPORT void spring_moment_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int spring_moment_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int spring_moment_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real spring_moment_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* spring_moment_name_in(casadi_int i) {
  switch (i) {
    case 0: return "spring";
    case 1: return "dpsi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* spring_moment_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* spring_moment_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* spring_moment_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int spring_moment_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int spring_moment_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* h_max:(geom[7])->(h_max) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3;
  a0=arg[0]? arg[0][0] : 0;
  a1=casadi_sq(a0);
  a2=arg[0]? arg[0][1] : 0;
  a3=casadi_sq(a2);
  a1=(a1+a3);
  a3=arg[0]? arg[0][4] : 0;
  a3=casadi_sq(a3);
  a1=(a1-a3);
  a3=-2.;
  a3=(a3*a0);
  a3=(a3*a2);
  a2=arg[0]? arg[0][5] : 0;
  a2=cos(a2);
  a3=(a3*a2);
  a1=(a1+a3);
  a1=sqrt(a1);
  if (res[0]!=0) res[0][0]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int h_max(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int h_max_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void h_max_release(int mem) {
}

CASADI_SYMBOL_EXPORT void h_max_incref(void) {
}

CASADI_SYMBOL_EXPORT void h_max_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int h_max_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int h_max_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real h_max_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* h_max_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* h_max_name_out(casadi_int i) {
  switch (i) {
    case 0: return "h_max";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* h_max_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* h_max_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int h_max_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int h_max_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_pose:(geom[7],h[6],alpha[6],y[4])->(theta[4],s[4],pitch,roll,centres[18],contacts[18],E[6],D[6]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a03=(a01*a02);
  a03=(-a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a00);
  a05=(a02*a05);
  a05=(a04-a05);
  a03=atan2(a03,a05);
  a06=arg[1]? arg[1][0] : 0;
  a07=arg[1]? arg[1][1] : 0;
  a08=(a06-a07);
  a09=arg[0]? arg[0][4] : 0;
  a10=arg[2]? arg[2][0] : 0;
  a11=cos(a10);
  a12=arg[2]? arg[2][1] : 0;
  a13=cos(a12);
  a14=(a11-a13);
  a14=(a09*a14);
  a08=(a08+a14);
  a05=casadi_sq(a05);
  a01=casadi_sq(a01);
  a14=casadi_sq(a02);
  a01=(a01*a14);
  a05=(a05+a01);
  a05=sqrt(a05);
  a08=(a08/a05);
  a01=asin(a08);
  a01=(a03+a01);
  a14=(-a01);
  if (res[0]!=0) res[0][0]=a14;
  a14=3.1415926535897931e+00;
  a15=arg[0]? arg[0][6] : 0;
  a16=sin(a15);
  a17=arg[0]? arg[0][3] : 0;
  a18=(a16*a17);
  a19=arg[0]? arg[0][2] : 0;
  a20=cos(a15);
  a20=(a17*a20);
  a20=(a19-a20);
  a18=atan2(a18,a20);
  a21=(a01-a00);
  a22=sin(a21);
  a22=(a02*a22);
  a07=(a22-a07);
  a23=arg[1]? arg[1][2] : 0;
  a07=(a07+a23);
  a23=arg[2]? arg[2][2] : 0;
  a24=cos(a23);
  a25=(a13-a24);
  a25=(a09*a25);
  a07=(a07-a25);
  a20=casadi_sq(a20);
  a16=casadi_sq(a16);
  a25=casadi_sq(a17);
  a16=(a16*a25);
  a20=(a20+a16);
  a20=sqrt(a20);
  a07=(a07/a20);
  a16=asin(a07);
  a16=(a18-a16);
  a25=(a16+a15);
  a26=(a14-a25);
  if (res[0]!=0) res[0][1]=a26;
  a26=arg[1]? arg[1][3] : 0;
  a27=arg[1]? arg[1][4] : 0;
  a28=(a26-a27);
  a29=arg[2]? arg[2][3] : 0;
  a30=cos(a29);
  a31=arg[2]? arg[2][4] : 0;
  a32=cos(a31);
  a33=(a30-a32);
  a33=(a09*a33);
  a28=(a28+a33);
  a28=(a28/a05);
  a05=asin(a28);
  a05=(a03+a05);
  a33=(-a05);
  if (res[0]!=0) res[0][2]=a33;
  a33=(a05-a00);
  a34=sin(a33);
  a34=(a02*a34);
  a27=(a34-a27);
  a35=arg[1]? arg[1][5] : 0;
  a27=(a27+a35);
  a35=arg[2]? arg[2][5] : 0;
  a36=cos(a35);
  a37=(a32-a36);
  a37=(a09*a37);
  a27=(a27-a37);
  a27=(a27/a20);
  a37=asin(a27);
  a37=(a18-a37);
  a38=(a37+a15);
  a14=(a14-a38);
  if (res[0]!=0) res[0][3]=a14;
  a08=(-a08);
  if (res[1]!=0) res[1][0]=a08;
  a08=(-a07);
  if (res[1]!=0) res[1][1]=a08;
  a28=(-a28);
  if (res[1]!=0) res[1][2]=a28;
  a28=(-a27);
  if (res[1]!=0) res[1][3]=a28;
  a28=-5.0000000000000000e-01;
  a07=asin(a07);
  a08=(a28*a07);
  a20=(a02/a20);
  a00=(a00-a03);
  a00=sin(a00);
  a20=(a20*a00);
  a20=asin(a20);
  a08=(a08-a20);
  a27=asin(a27);
  a28=(a28*a27);
  a08=(a08+a28);
  if (res[2]!=0) res[2][0]=a08;
  a08=5.0000000000000000e-01;
  a28=arg[3]? arg[3][3] : 0;
  a08=(a08/a28);
  a30=(a30*a09);
  a20=(a26+a30);
  a00=sin(a05);
  a00=(a04*a00);
  a03=(a20-a00);
  a14=sin(a01);
  a14=(a04*a14);
  a11=(a11*a09);
  a39=(a14-a11);
  a39=(a39-a06);
  a40=sin(a25);
  a40=(a17*a40);
  a39=(a39-a40);
  a40=(a03+a39);
  a41=sin(a38);
  a41=(a41*a17);
  a40=(a40+a41);
  a08=(a08*a40);
  a08=asin(a08);
  a08=(-a08);
  if (res[3]!=0) res[3][0]=a08;
  a01=cos(a01);
  a01=(a01*a04);
  a15=(a18+a15);
  a08=(a15-a07);
  a40=cos(a08);
  a40=(a17*a40);
  a42=(a01-a40);
  if (res[4]!=0) res[4][0]=a42;
  a42=arg[3]? arg[3][0] : 0;
  if (res[4]!=0) res[4][1]=a42;
  a11=(a11+a06);
  if (res[4]!=0) res[4][2]=a11;
  a21=cos(a21);
  a21=(a21*a02);
  a43=(a21-a40);
  if (res[4]!=0) res[4][3]=a43;
  a43=arg[3]? arg[3][1] : 0;
  if (res[4]!=0) res[4][4]=a43;
  a11=(a11-a14);
  a22=(a22+a11);
  if (res[4]!=0) res[4][5]=a22;
  a07=(a07-a18);
  a14=cos(a07);
  a14=(a19*a14);
  a14=(-a14);
  if (res[4]!=0) res[4][6]=a14;
  a14=arg[3]? arg[3][2] : 0;
  if (res[4]!=0) res[4][7]=a14;
  a08=sin(a08);
  a08=(a17*a08);
  a08=(a11+a08);
  a07=sin(a07);
  a07=(a19*a07);
  a07=(a08+a07);
  if (res[4]!=0) res[4][8]=a07;
  a05=cos(a05);
  a05=(a05*a04);
  a15=(a15-a27);
  a04=cos(a15);
  a04=(a17*a04);
  a07=(a05-a04);
  if (res[4]!=0) res[4][9]=a07;
  a07=(-a42);
  if (res[4]!=0) res[4][10]=a07;
  if (res[4]!=0) res[4][11]=a20;
  a33=cos(a33);
  a33=(a33*a02);
  a02=(a33-a04);
  if (res[4]!=0) res[4][12]=a02;
  a02=(-a43);
  if (res[4]!=0) res[4][13]=a02;
  a34=(a34+a03);
  if (res[4]!=0) res[4][14]=a34;
  a27=(a27-a18);
  a18=cos(a27);
  a18=(a19*a18);
  a18=(-a18);
  if (res[4]!=0) res[4][15]=a18;
  a18=(-a14);
  if (res[4]!=0) res[4][16]=a18;
  a15=sin(a15);
  a15=(a17*a15);
  a15=(a03+a15);
  a27=sin(a27);
  a27=(a19*a27);
  a27=(a15+a27);
  if (res[4]!=0) res[4][17]=a27;
  a25=cos(a25);
  a25=(a17*a25);
  a01=(a01-a25);
  a10=sin(a10);
  a10=(a09*a10);
  a01=(a01-a10);
  if (res[5]!=0) res[5][0]=a01;
  if (res[5]!=0) res[5][1]=a42;
  if (res[5]!=0) res[5][2]=a06;
  a21=(a21-a25);
  a12=sin(a12);
  a12=(a09*a12);
  a21=(a21-a12);
  if (res[5]!=0) res[5][3]=a21;
  if (res[5]!=0) res[5][4]=a43;
  a13=(a13*a09);
  a22=(a22-a13);
  if (res[5]!=0) res[5][5]=a22;
  a22=cos(a16);
  a22=(a19*a22);
  a23=sin(a23);
  a23=(a09*a23);
  a22=(a22+a23);
  a22=(-a22);
  if (res[5]!=0) res[5][6]=a22;
  if (res[5]!=0) res[5][7]=a14;
  a24=(a24*a09);
  a39=(a39+a24);
  a16=sin(a16);
  a16=(a19*a16);
  a39=(a39+a16);
  a39=(-a39);
  if (res[5]!=0) res[5][8]=a39;
  a38=cos(a38);
  a17=(a17*a38);
  a05=(a05-a17);
  a29=sin(a29);
  a29=(a09*a29);
  a05=(a05-a29);
  if (res[5]!=0) res[5][9]=a05;
  if (res[5]!=0) res[5][10]=a07;
  if (res[5]!=0) res[5][11]=a26;
  a33=(a33-a17);
  a31=sin(a31);
  a31=(a09*a31);
  a33=(a33-a31);
  if (res[5]!=0) res[5][12]=a33;
  if (res[5]!=0) res[5][13]=a02;
  a32=(a32*a09);
  a34=(a34-a32);
  if (res[5]!=0) res[5][14]=a34;
  a34=cos(a37);
  a34=(a19*a34);
  a35=sin(a35);
  a35=(a09*a35);
  a34=(a34+a35);
  a34=(-a34);
  if (res[5]!=0) res[5][15]=a34;
  if (res[5]!=0) res[5][16]=a18;
  a26=(a26-a00);
  a26=(a26+a30);
  a26=(a26+a41);
  a36=(a36*a09);
  a26=(a26-a36);
  a37=sin(a37);
  a19=(a19*a37);
  a26=(a26-a19);
  if (res[5]!=0) res[5][17]=a26;
  a40=(-a40);
  if (res[6]!=0) res[6][0]=a40;
  if (res[6]!=0) res[6][1]=a28;
  if (res[6]!=0) res[6][2]=a11;
  a04=(-a04);
  if (res[6]!=0) res[6][3]=a04;
  a04=(-a28);
  if (res[6]!=0) res[6][4]=a04;
  if (res[6]!=0) res[6][5]=a03;
  a03=0.;
  if (res[7]!=0) res[7][0]=a03;
  if (res[7]!=0) res[7][1]=a28;
  if (res[7]!=0) res[7][2]=a08;
  if (res[7]!=0) res[7][3]=a03;
  if (res[7]!=0) res[7][4]=a04;
  if (res[7]!=0) res[7][5]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_pose_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_pose_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_pose_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_pose_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_pose_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int full_pose_n_out(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_real full_pose_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_pose_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "h";
    case 2: return "alpha";
    case 3: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_pose_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "s";
    case 2: return "pitch";
    case 3: return "roll";
    case 4: return "centres";
    case 5: return "contacts";
    case 6: return "E";
    case 7: return "D";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_pose_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s7;
    case 2: return casadi_s7;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_pose_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s8;
    case 5: return casadi_s8;
    case 6: return casadi_s7;
    case 7: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_pose_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_pose_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_statics:(geom[7],theta[4],h[6],alpha[6],y[4],cg[3],u[3],e1[3],e2[3],loads[2],M_k[2])->(A[49],b[7]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55;
  a00=1.;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[6]? arg[6][1] : 0;
  a03=(a01*a02);
  a04=arg[6]? arg[6][2] : 0;
  a05=arg[4]? arg[4][0] : 0;
  a06=(a04*a05);
  a03=(a03-a06);
  a07=arg[7]? arg[7][0] : 0;
  a08=(a03*a07);
  a09=arg[6]? arg[6][0] : 0;
  a05=(a09*a05);
  a10=arg[0]? arg[0][3] : 0;
  a11=arg[1]? arg[1][1] : 0;
  a12=cos(a11);
  a12=(a10*a12);
  a13=arg[0]? arg[0][0] : 0;
  a14=arg[1]? arg[1][0] : 0;
  a15=cos(a14);
  a15=(a13*a15);
  a16=arg[0]? arg[0][4] : 0;
  a17=arg[3]? arg[3][0] : 0;
  a18=sin(a17);
  a18=(a16*a18);
  a18=(a15-a18);
  a19=(a12+a18);
  a20=(a19*a02);
  a20=(a05-a20);
  a21=arg[7]? arg[7][2] : 0;
  a22=(a20*a21);
  a08=(a08+a22);
  a22=(a01*a09);
  a19=(a19*a04);
  a22=(a22-a19);
  a23=arg[7]? arg[7][1] : 0;
  a24=(a22*a23);
  a08=(a08-a24);
  if (res[0]!=0) res[0][1]=a08;
  a08=arg[8]? arg[8][0] : 0;
  a03=(a03*a08);
  a24=arg[8]? arg[8][2] : 0;
  a20=(a20*a24);
  a03=(a03+a20);
  a20=arg[8]? arg[8][1] : 0;
  a22=(a22*a20);
  a03=(a03-a22);
  if (res[0]!=0) res[0][2]=a03;
  a03=sin(a14);
  a03=(a13*a03);
  a17=cos(a17);
  a17=(a16*a17);
  a22=(a03+a17);
  a25=(a22*a09);
  a18=(a18*a04);
  a25=(a25+a18);
  if (res[0]!=0) res[0][3]=a25;
  a25=sin(a11);
  a25=(a10*a25);
  a18=(a22+a25);
  a26=(a18*a09);
  a19=(a19+a26);
  if (res[0]!=0) res[0][4]=a19;
  a19=0.;
  if (res[0]!=0) res[0][5]=a19;
  if (res[0]!=0) res[0][6]=a19;
  if (res[0]!=0) res[0][7]=a00;
  a26=arg[4]? arg[4][1] : 0;
  a27=(a09*a26);
  a28=arg[0]? arg[0][1] : 0;
  a29=arg[0]? arg[0][5] : 0;
  a14=(a14+a29);
  a30=cos(a14);
  a30=(a28*a30);
  a31=arg[3]? arg[3][1] : 0;
  a32=sin(a31);
  a32=(a16*a32);
  a32=(a30-a32);
  a33=(a32+a12);
  a34=(a33*a02);
  a34=(a27-a34);
  a35=(a34*a21);
  a22=(a22+a01);
  a14=sin(a14);
  a14=(a28*a14);
  a22=(a22-a14);
  a31=cos(a31);
  a31=(a16*a31);
  a36=(a22-a31);
  a37=(a36*a02);
  a26=(a04*a26);
  a37=(a37-a26);
  a38=(a37*a07);
  a35=(a35+a38);
  a36=(a36*a09);
  a33=(a33*a04);
  a36=(a36-a33);
  a38=(a36*a23);
  a35=(a35-a38);
  if (res[0]!=0) res[0][8]=a35;
  a34=(a34*a24);
  a37=(a37*a08);
  a34=(a34+a37);
  a36=(a36*a20);
  a34=(a34-a36);
  if (res[0]!=0) res[0][9]=a34;
  a32=(a32*a04);
  a31=(a31+a14);
  a34=(a31*a09);
  a32=(a32+a34);
  if (res[0]!=0) res[0][10]=a32;
  a31=(a25+a31);
  a31=(a09*a31);
  a33=(a33+a31);
  if (res[0]!=0) res[0][11]=a33;
  if (res[0]!=0) res[0][12]=a19;
  if (res[0]!=0) res[0][13]=a19;
  if (res[0]!=0) res[0][14]=a00;
  a33=arg[4]? arg[4][2] : 0;
  a31=(a09*a33);
  a32=arg[0]? arg[0][6] : 0;
  a34=(a11+a32);
  a36=cos(a34);
  a37=arg[0]? arg[0][2] : 0;
  a35=(a36*a37);
  a38=arg[3]? arg[3][2] : 0;
  a39=sin(a38);
  a39=(a16*a39);
  a39=(a35-a39);
  a40=(a39*a02);
  a40=(a31-a40);
  a41=(a40*a21);
  a18=(a18+a01);
  a34=sin(a34);
  a34=(a37*a34);
  a42=(a18-a34);
  a38=cos(a38);
  a38=(a16*a38);
  a43=(a42-a38);
  a44=(a43*a02);
  a33=(a04*a33);
  a44=(a44-a33);
  a45=(a44*a07);
  a41=(a41+a45);
  a43=(a43*a09);
  a39=(a39*a04);
  a43=(a43-a39);
  a45=(a43*a23);
  a41=(a41-a45);
  if (res[0]!=0) res[0][15]=a41;
  a40=(a40*a24);
  a44=(a44*a08);
  a40=(a40+a44);
  a43=(a43*a20);
  a40=(a40-a43);
  if (res[0]!=0) res[0][16]=a40;
  if (res[0]!=0) res[0][17]=a19;
  a38=(a38+a34);
  a38=(a09*a38);
  a39=(a39+a38);
  if (res[0]!=0) res[0][18]=a39;
  if (res[0]!=0) res[0][19]=a19;
  if (res[0]!=0) res[0][20]=a19;
  if (res[0]!=0) res[0][21]=a00;
  a39=arg[2]? arg[2][3] : 0;
  a38=(a39*a02);
  a06=(a06+a38);
  a38=(a06*a07);
  a40=arg[1]? arg[1][3] : 0;
  a43=cos(a40);
  a43=(a10*a43);
  a44=arg[1]? arg[1][2] : 0;
  a41=cos(a44);
  a41=(a13*a41);
  a45=arg[3]? arg[3][3] : 0;
  a46=sin(a45);
  a46=(a16*a46);
  a46=(a41-a46);
  a47=(a43+a46);
  a48=(a47*a02);
  a05=(a05+a48);
  a48=(a05*a21);
  a38=(a38-a48);
  a48=(a39*a09);
  a47=(a47*a04);
  a48=(a48-a47);
  a49=(a48*a23);
  a38=(a38-a49);
  if (res[0]!=0) res[0][22]=a38;
  a06=(a06*a08);
  a05=(a05*a24);
  a06=(a06-a05);
  a48=(a48*a20);
  a06=(a06-a48);
  if (res[0]!=0) res[0][23]=a06;
  if (res[0]!=0) res[0][24]=a19;
  if (res[0]!=0) res[0][25]=a19;
  a46=(a46*a04);
  a06=sin(a44);
  a06=(a13*a06);
  a45=cos(a45);
  a45=(a16*a45);
  a48=(a06+a45);
  a05=(a48*a09);
  a46=(a46+a05);
  if (res[0]!=0) res[0][26]=a46;
  a46=sin(a40);
  a46=(a10*a46);
  a05=(a48+a46);
  a38=(a05*a09);
  a47=(a47+a38);
  if (res[0]!=0) res[0][27]=a47;
  if (res[0]!=0) res[0][28]=a00;
  a48=(a48+a39);
  a44=(a44+a29);
  a47=sin(a44);
  a47=(a28*a47);
  a48=(a48-a47);
  a38=arg[3]? arg[3][4] : 0;
  a49=cos(a38);
  a49=(a16*a49);
  a50=(a48-a49);
  a51=(a50*a02);
  a26=(a26+a51);
  a51=(a26*a07);
  a44=cos(a44);
  a44=(a28*a44);
  a38=sin(a38);
  a38=(a16*a38);
  a38=(a44-a38);
  a52=(a43+a38);
  a53=(a52*a02);
  a27=(a27+a53);
  a53=(a27*a21);
  a51=(a51-a53);
  a50=(a50*a09);
  a52=(a52*a04);
  a50=(a50-a52);
  a53=(a50*a23);
  a51=(a51-a53);
  if (res[0]!=0) res[0][29]=a51;
  a26=(a26*a08);
  a27=(a27*a24);
  a26=(a26-a27);
  a50=(a50*a20);
  a26=(a26-a50);
  if (res[0]!=0) res[0][30]=a26;
  if (res[0]!=0) res[0][31]=a19;
  if (res[0]!=0) res[0][32]=a19;
  a38=(a38*a04);
  a49=(a49+a47);
  a26=(a49*a09);
  a38=(a38+a26);
  if (res[0]!=0) res[0][33]=a38;
  a49=(a46+a49);
  a49=(a09*a49);
  a52=(a52+a49);
  if (res[0]!=0) res[0][34]=a52;
  if (res[0]!=0) res[0][35]=a00;
  a05=(a05+a39);
  a52=(a40+a32);
  a49=sin(a52);
  a49=(a37*a49);
  a38=(a05-a49);
  a26=arg[3]? arg[3][5] : 0;
  a50=cos(a26);
  a50=(a16*a50);
  a27=(a38-a50);
  a51=(a27*a02);
  a33=(a33+a51);
  a51=(a33*a07);
  a52=cos(a52);
  a53=(a52*a37);
  a26=sin(a26);
  a16=(a16*a26);
  a16=(a53-a16);
  a26=(a16*a02);
  a31=(a31+a26);
  a26=(a31*a21);
  a51=(a51-a26);
  a27=(a27*a09);
  a16=(a16*a04);
  a27=(a27-a16);
  a26=(a27*a23);
  a51=(a51-a26);
  if (res[0]!=0) res[0][36]=a51;
  a33=(a33*a08);
  a31=(a31*a24);
  a33=(a33-a31);
  a27=(a27*a20);
  a33=(a33-a27);
  if (res[0]!=0) res[0][37]=a33;
  if (res[0]!=0) res[0][38]=a19;
  if (res[0]!=0) res[0][39]=a19;
  if (res[0]!=0) res[0][40]=a19;
  a50=(a50+a49);
  a50=(a09*a50);
  a16=(a16+a50);
  if (res[0]!=0) res[0][41]=a16;
  if (res[0]!=0) res[0][42]=a19;
  if (res[0]!=0) res[0][43]=a19;
  if (res[0]!=0) res[0][44]=a19;
  if (res[0]!=0) res[0][45]=a19;
  if (res[0]!=0) res[0][46]=a00;
  if (res[0]!=0) res[0][47]=a19;
  if (res[0]!=0) res[0][48]=a00;
  a19=arg[9]? arg[9][0] : 0;
  a16=6.;
  a50=arg[9]? arg[9][1] : 0;
  a16=(a16*a50);
  a16=(a19+a16);
  if (res[1]!=0) res[1][0]=a16;
  a16=5.0000000000000000e-01;
  a33=(a12+a15);
  a27=(2.*a33);
  a27=(a27*a50);
  a27=(a27*a04);
  a17=(a17+a01);
  a01=(2.*a50);
  a31=(a01*a09);
  a51=(a17*a31);
  a26=(a45+a39);
  a54=(a31*a26);
  a51=(a51+a54);
  a54=(a31*a22);
  a51=(a51+a54);
  a54=(a31*a42);
  a51=(a51+a54);
  a54=(a31*a48);
  a51=(a51+a54);
  a31=(a31*a38);
  a51=(a51+a31);
  a05=(a18+a05);
  a11=(a16*a11);
  a11=(a32+a11);
  a40=(a16*a40);
  a11=(a11+a40);
  a40=cos(a32);
  a40=(a10*a40);
  a40=(a37-a40);
  a31=casadi_sq(a40);
  a32=sin(a32);
  a54=casadi_sq(a32);
  a55=casadi_sq(a10);
  a54=(a54*a55);
  a31=(a31+a54);
  a31=sqrt(a31);
  a31=(a28/a31);
  a54=sin(a29);
  a54=(a28*a54);
  a54=(-a54);
  a55=cos(a29);
  a28=(a28*a55);
  a13=(a13-a28);
  a54=atan2(a54,a13);
  a29=(a29-a54);
  a29=sin(a29);
  a31=(a31*a29);
  a31=asin(a31);
  a11=(a11+a31);
  a32=(a32*a10);
  a32=atan2(a32,a40);
  a11=(a11+a32);
  a32=sin(a11);
  a40=arg[5]? arg[5][0] : 0;
  a10=(a32*a40);
  a31=-2.5000000000000000e-01;
  a18=(a18-a06);
  a18=(a18-a45);
  a18=(a18-a46);
  a18=(a18-a39);
  a39=casadi_sq(a18);
  a31=(a31*a39);
  a39=arg[4]? arg[4][3] : 0;
  a45=casadi_sq(a39);
  a31=(a31/a45);
  a00=(a00+a31);
  a00=sqrt(a00);
  a00=(2.*a00);
  a31=(a10*a00);
  a05=(a05+a31);
  a18=(a18/a39);
  a39=arg[5]? arg[5][1] : 0;
  a31=(a18*a39);
  a05=(a05+a31);
  a11=cos(a11);
  a31=arg[5]? arg[5][2] : 0;
  a45=(a11*a31);
  a29=(a00*a45);
  a05=(a05-a29);
  a05=(a19*a05);
  a29=(a05*a09);
  a51=(a51+a29);
  a29=(2.*a19);
  a11=(a11*a40);
  a32=(a32*a31);
  a11=(a11+a32);
  a29=(a29*a11);
  a11=(a29*a04);
  a51=(a51+a11);
  a27=(a27-a51);
  a51=(a43+a41);
  a11=(2.*a51);
  a11=(a11*a50);
  a11=(a11*a04);
  a27=(a27+a11);
  a12=(a30+a12);
  a11=(2.*a12);
  a11=(a11*a50);
  a11=(a11*a04);
  a27=(a27+a11);
  a43=(a43+a44);
  a11=(2.*a43);
  a11=(a11*a50);
  a11=(a11*a04);
  a27=(a27+a11);
  a36=(2.*a36);
  a36=(a36*a50);
  a36=(a36*a04);
  a36=(a36*a37);
  a27=(a27+a36);
  a52=(2.*a52);
  a52=(a52*a50);
  a52=(a52*a04);
  a52=(a52*a37);
  a27=(a27+a52);
  a52=(a16*a27);
  a52=(a52*a23);
  a01=(a01*a02);
  a17=(a17*a01);
  a26=(a26*a01);
  a17=(a17+a26);
  a05=(a05*a02);
  a17=(a17+a05);
  a22=(a22*a01);
  a17=(a17+a22);
  a42=(a42*a01);
  a17=(a17+a42);
  a48=(a48*a01);
  a17=(a17+a48);
  a38=(a38*a01);
  a17=(a17+a38);
  a00=(a00*a39);
  a45=(a18*a45);
  a00=(a00+a45);
  a10=(a10*a18);
  a00=(a00-a10);
  a19=(a19*a00);
  a00=(a19*a04);
  a17=(a17-a00);
  a00=(a16*a17);
  a00=(a00*a07);
  a52=(a52+a00);
  a00=-5.0000000000000000e-01;
  a07=(a35*a01);
  a10=(a53*a01);
  a07=(a07+a10);
  a10=(a01*a33);
  a07=(a07+a10);
  a10=(a01*a51);
  a07=(a07+a10);
  a10=(a01*a12);
  a07=(a07+a10);
  a01=(a01*a43);
  a07=(a07+a01);
  a19=(a19*a09);
  a07=(a07-a19);
  a29=(a29*a02);
  a07=(a07-a29);
  a29=(a00*a07);
  a29=(a29*a21);
  a52=(a52+a29);
  if (res[1]!=0) res[1][1]=a52;
  a27=(a16*a27);
  a27=(a27*a20);
  a16=(a16*a17);
  a16=(a16*a08);
  a27=(a27+a16);
  a00=(a00*a07);
  a00=(a00*a24);
  a27=(a27+a00);
  if (res[1]!=0) res[1][2]=a27;
  a27=arg[10]? arg[10][0] : 0;
  a00=(a50*a09);
  a24=(a03*a00);
  a27=(a27+a24);
  a24=(a00*a14);
  a27=(a27+a24);
  a24=(a50*a04);
  a30=(a24*a30);
  a27=(a27+a30);
  a15=(a24*a15);
  a27=(a27+a15);
  if (res[1]!=0) res[1][3]=a27;
  a35=(a35*a04);
  a34=(a34*a09);
  a35=(a35+a34);
  a33=(a33*a04);
  a35=(a35+a33);
  a12=(a12*a04);
  a35=(a35+a12);
  a03=(a03+a25);
  a03=(a09*a03);
  a35=(a35+a03);
  a25=(a25+a14);
  a25=(a09*a25);
  a35=(a35+a25);
  a35=(a50*a35);
  if (res[1]!=0) res[1][4]=a35;
  a35=arg[10]? arg[10][1] : 0;
  a25=(a00*a06);
  a35=(a35+a25);
  a00=(a00*a47);
  a35=(a35+a00);
  a41=(a24*a41);
  a35=(a35+a41);
  a24=(a24*a44);
  a35=(a35+a24);
  if (res[1]!=0) res[1][5]=a35;
  a53=(a53*a04);
  a49=(a49*a09);
  a53=(a53+a49);
  a51=(a51*a04);
  a53=(a53+a51);
  a43=(a43*a04);
  a53=(a53+a43);
  a06=(a06+a46);
  a06=(a09*a06);
  a53=(a53+a06);
  a46=(a46+a47);
  a09=(a09*a46);
  a53=(a53+a09);
  a50=(a50*a53);
  if (res[1]!=0) res[1][6]=a50;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_statics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_statics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_statics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_statics_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_statics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_statics_n_in(void) { return 11;}

CASADI_SYMBOL_EXPORT casadi_int full_statics_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real full_statics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_statics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "y";
    case 5: return "cg";
    case 6: return "u";
    case 7: return "e1";
    case 8: return "e2";
    case 9: return "loads";
    case 10: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_statics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_statics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    case 5: return casadi_s1;
    case 6: return casadi_s1;
    case 7: return casadi_s1;
    case 8: return casadi_s1;
    case 9: return casadi_s4;
    case 10: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_statics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_statics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 11;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_statics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 11*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_body:(geom[7],theta[4],h[6],alpha[6],y[4],cg[3],W_b,rho[2])->(cg_xy[2],P[2],tau) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46;
  a00=arg[0]? arg[0][6] : 0;
  a01=5.0000000000000000e-01;
  a02=arg[1]? arg[1][1] : 0;
  a03=(a01*a02);
  a03=(a00+a03);
  a04=arg[1]? arg[1][3] : 0;
  a05=(a01*a04);
  a03=(a03+a05);
  a05=sin(a00);
  a06=arg[0]? arg[0][3] : 0;
  a07=(a05*a06);
  a08=arg[0]? arg[0][2] : 0;
  a00=cos(a00);
  a09=(a00*a06);
  a10=(a08-a09);
  a07=atan2(a07,a10);
  a03=(a03+a07);
  a07=arg[0]? arg[0][1] : 0;
  a11=arg[0]? arg[0][5] : 0;
  a12=sin(a11);
  a12=(a07*a12);
  a12=(-a12);
  a13=arg[0]? arg[0][0] : 0;
  a14=cos(a11);
  a14=(a07*a14);
  a14=(a13-a14);
  a12=atan2(a12,a14);
  a11=(a11-a12);
  a11=sin(a11);
  a07=(a07*a11);
  a11=casadi_sq(a06);
  a05=casadi_sq(a05);
  a05=(a11*a05);
  a10=casadi_sq(a10);
  a10=(a05+a10);
  a10=sqrt(a10);
  a10=(a07/a10);
  a10=asin(a10);
  a10=(a03+a10);
  a12=sin(a10);
  a14=arg[5]? arg[5][2] : 0;
  a15=(a12*a14);
  a10=cos(a10);
  a16=arg[5]? arg[5][0] : 0;
  a17=(a10*a16);
  a15=(a15+a17);
  a17=(-a15);
  if (res[0]!=0) res[0][0]=a17;
  a17=arg[5]? arg[5][1] : 0;
  a18=1.;
  a19=-2.5000000000000000e-01;
  a20=arg[4]? arg[4][3] : 0;
  a21=casadi_sq(a20);
  a22=(a19/a21);
  a23=arg[1]? arg[1][0] : 0;
  a23=sin(a23);
  a24=(a23*a13);
  a02=sin(a02);
  a25=(a02*a06);
  a26=(a24+a25);
  a27=arg[3]? arg[3][0] : 0;
  a27=cos(a27);
  a28=arg[0]? arg[0][4] : 0;
  a29=(a27*a28);
  a26=(a26+a29);
  a30=arg[2]? arg[2][0] : 0;
  a26=(a26+a30);
  a31=arg[1]? arg[1][2] : 0;
  a31=sin(a31);
  a32=(a31*a13);
  a26=(a26-a32);
  a04=sin(a04);
  a33=(a04*a06);
  a26=(a26-a33);
  a34=arg[3]? arg[3][3] : 0;
  a34=cos(a34);
  a35=(a34*a28);
  a26=(a26-a35);
  a36=arg[2]? arg[2][3] : 0;
  a26=(a26-a36);
  a37=casadi_sq(a26);
  a22=(a22*a37);
  a18=(a18+a22);
  a18=sqrt(a18);
  a18=(a17*a18);
  a26=(a01*a26);
  a26=(a26/a20);
  a10=(a26*a10);
  a10=(a10*a14);
  a18=(a18+a10);
  a12=(a12*a26);
  a12=(a12*a16);
  a18=(a18-a12);
  if (res[0]!=0) res[0][1]=a18;
  a18=2.;
  a18=(a18/a20);
  a20=arg[7]? arg[7][0] : 0;
  a20=(a18*a20);
  a12=(a19*a20);
  a26=casadi_sq(a08);
  a05=(a05+a26);
  a00=casadi_sq(a00);
  a00=(a11*a00);
  a05=(a05+a00);
  a00=-2.;
  a09=(a00*a09);
  a09=(a09*a08);
  a05=(a05+a09);
  a05=sqrt(a05);
  a07=(a07/a05);
  a07=asin(a07);
  a03=(a03+a07);
  a07=sin(a03);
  a16=(a16*a07);
  a07=arg[6]? arg[6][0] : 0;
  a05=(a07/a21);
  a09=(a05*a30);
  a08=(a16*a09);
  a26=(a19*a08);
  a12=(a12+a26);
  a26=(a05*a36);
  a03=cos(a03);
  a14=(a14*a03);
  a03=(a26*a14);
  a10=(a19*a03);
  a12=(a12+a10);
  a10=(a05*a16);
  a22=(a24*a10);
  a37=(a19*a22);
  a12=(a12+a37);
  a37=(a05*a14);
  a38=(a32*a37);
  a39=(a19*a38);
  a12=(a12+a39);
  a39=(a25*a10);
  a40=(a19*a39);
  a12=(a12+a40);
  a40=(a33*a37);
  a41=(a19*a40);
  a12=(a12+a41);
  a41=(a29*a10);
  a42=(a19*a41);
  a12=(a12+a42);
  a42=(a35*a37);
  a43=(a19*a42);
  a12=(a12+a43);
  a01=(a01*a07);
  a12=(a12+a01);
  a43=2.5000000000000000e-01;
  a44=arg[7]? arg[7][1] : 0;
  a18=(a18*a44);
  a44=(a43*a18);
  a12=(a12+a44);
  a26=(a26*a16);
  a16=(a43*a26);
  a12=(a12+a16);
  a09=(a09*a14);
  a14=(a43*a09);
  a12=(a12+a14);
  a14=(a32*a10);
  a16=(a43*a14);
  a12=(a12+a16);
  a16=(a24*a37);
  a44=(a43*a16);
  a12=(a12+a44);
  a44=(a33*a10);
  a45=(a43*a44);
  a12=(a12+a45);
  a45=(a25*a37);
  a46=(a43*a45);
  a12=(a12+a46);
  a10=(a35*a10);
  a46=(a43*a10);
  a12=(a12+a46);
  a37=(a29*a37);
  a46=(a43*a37);
  a12=(a12+a46);
  a05=(a05*a17);
  a17=4.;
  a17=(a17*a21);
  a21=casadi_sq(a30);
  a46=casadi_sq(a36);
  a21=(a21+a46);
  a17=(a17-a21);
  a21=casadi_sq(a02);
  a21=(a11*a21);
  a17=(a17-a21);
  a21=casadi_sq(a04);
  a21=(a11*a21);
  a17=(a17-a21);
  a21=(2.*a30);
  a46=(a24*a21);
  a17=(a17-a46);
  a46=(a25*a21);
  a17=(a17-a46);
  a24=(2.*a24);
  a46=(a25*a24);
  a17=(a17-a46);
  a21=(a29*a21);
  a17=(a17-a21);
  a24=(a29*a24);
  a17=(a17-a24);
  a24=(2.*a36);
  a21=(a32*a24);
  a17=(a17-a21);
  a21=(a33*a24);
  a17=(a17-a21);
  a32=(2.*a32);
  a21=(a33*a32);
  a17=(a17-a21);
  a24=(a35*a24);
  a17=(a17-a24);
  a32=(a35*a32);
  a17=(a17-a32);
  a32=casadi_sq(a13);
  a24=casadi_sq(a23);
  a24=(a32*a24);
  a17=(a17-a24);
  a24=casadi_sq(a31);
  a24=(a32*a24);
  a17=(a17-a24);
  a24=casadi_sq(a28);
  a21=casadi_sq(a27);
  a21=(a24*a21);
  a17=(a17-a21);
  a21=casadi_sq(a34);
  a21=(a24*a21);
  a17=(a17-a21);
  a25=(a00*a25);
  a25=(a25*a29);
  a17=(a17+a25);
  a00=(a00*a33);
  a00=(a00*a35);
  a17=(a17+a00);
  a00=(2.*a30);
  a00=(a00*a36);
  a17=(a17+a00);
  a11=(2.*a11);
  a11=(a11*a02);
  a11=(a11*a04);
  a17=(a17+a11);
  a11=(2.*a23);
  a11=(a11*a31);
  a11=(a11*a32);
  a17=(a17+a11);
  a11=(2.*a23);
  a11=(a11*a36);
  a11=(a11*a13);
  a17=(a17+a11);
  a11=(2.*a02);
  a11=(a11*a36);
  a11=(a11*a06);
  a17=(a17+a11);
  a11=(2.*a27);
  a11=(a11*a34);
  a11=(a11*a24);
  a17=(a17+a11);
  a11=(2.*a27);
  a11=(a11*a36);
  a11=(a11*a28);
  a17=(a17+a11);
  a11=(2.*a31);
  a11=(a11*a30);
  a11=(a11*a13);
  a17=(a17+a11);
  a11=(2.*a04);
  a11=(a11*a30);
  a11=(a11*a06);
  a17=(a17+a11);
  a11=(2.*a34);
  a11=(a11*a30);
  a11=(a11*a28);
  a17=(a17+a11);
  a11=(2.*a23);
  a11=(a11*a04);
  a11=(a11*a13);
  a11=(a11*a06);
  a17=(a17+a11);
  a23=(2.*a23);
  a23=(a23*a34);
  a23=(a23*a13);
  a23=(a23*a28);
  a17=(a17+a23);
  a23=(2.*a02);
  a23=(a23*a31);
  a23=(a23*a13);
  a23=(a23*a06);
  a17=(a17+a23);
  a02=(2.*a02);
  a02=(a02*a34);
  a02=(a02*a06);
  a02=(a02*a28);
  a17=(a17+a02);
  a02=(2.*a27);
  a02=(a02*a31);
  a02=(a02*a13);
  a02=(a02*a28);
  a17=(a17+a02);
  a27=(2.*a27);
  a27=(a27*a04);
  a27=(a27*a06);
  a27=(a27*a28);
  a17=(a17+a27);
  a17=sqrt(a17);
  a05=(a05*a17);
  a17=(a43*a05);
  a12=(a12+a17);
  if (res[1]!=0) res[1][0]=a12;
  a18=(a19*a18);
  a26=(a19*a26);
  a18=(a18+a26);
  a09=(a19*a09);
  a18=(a18+a09);
  a14=(a19*a14);
  a18=(a18+a14);
  a16=(a19*a16);
  a18=(a18+a16);
  a44=(a19*a44);
  a18=(a18+a44);
  a45=(a19*a45);
  a18=(a18+a45);
  a10=(a19*a10);
  a18=(a18+a10);
  a37=(a19*a37);
  a18=(a18+a37);
  a19=(a19*a05);
  a18=(a18+a19);
  a18=(a18+a01);
  a20=(a43*a20);
  a18=(a18+a20);
  a08=(a43*a08);
  a18=(a18+a08);
  a03=(a43*a03);
  a18=(a18+a03);
  a22=(a43*a22);
  a18=(a18+a22);
  a38=(a43*a38);
  a18=(a18+a38);
  a39=(a43*a39);
  a18=(a18+a39);
  a40=(a43*a40);
  a18=(a18+a40);
  a41=(a43*a41);
  a18=(a18+a41);
  a43=(a43*a42);
  a18=(a18+a43);
  if (res[1]!=0) res[1][1]=a18;
  a18=-5.0000000000000000e-01;
  a18=(a18*a15);
  a18=(a18*a07);
  if (res[2]!=0) res[2][0]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_body(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_body_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_body_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_body_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_body_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_body_n_in(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_int full_body_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real full_body_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_body_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "y";
    case 5: return "cg";
    case 6: return "W_b";
    case 7: return "rho";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_body_name_out(casadi_int i) {
  switch (i) {
    case 0: return "cg_xy";
    case 1: return "P";
    case 2: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_body_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    case 5: return casadi_s1;
    case 6: return casadi_s3;
    case 7: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_body_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_body_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_body_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_traction:(geom[7],theta[4],h[6],alpha[6],y[4],cg[3],u[3],loads[2],M_k[2])->(A[190],b[10],normal[18],tangent[18]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86;
  a00=arg[3]? arg[3][0] : 0;
  a01=sin(a00);
  if (res[0]!=0) res[0][0]=a01;
  a02=0.;
  if (res[0]!=0) res[0][1]=a02;
  a00=cos(a00);
  if (res[0]!=0) res[0][2]=a00;
  a03=arg[4]? arg[4][0] : 0;
  a04=(a00*a03);
  if (res[0]!=0) res[0][3]=a04;
  a05=arg[2]? arg[2][0] : 0;
  a06=(a01*a05);
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[1]? arg[1][1] : 0;
  a09=cos(a08);
  a09=(a07*a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=arg[1]? arg[1][0] : 0;
  a12=cos(a11);
  a12=(a10*a12);
  a13=arg[0]? arg[0][4] : 0;
  a14=(a01*a13);
  a14=(a12-a14);
  a15=(a09+a14);
  a16=(a00*a15);
  a06=(a06-a16);
  if (res[0]!=0) res[0][4]=a06;
  a06=(a01*a03);
  a06=(-a06);
  if (res[0]!=0) res[0][5]=a06;
  a17=(a00*a13);
  a18=sin(a11);
  a18=(a10*a18);
  a19=(a17+a18);
  a20=(a01*a19);
  a21=(a00*a14);
  a20=(a20+a21);
  a20=(-a20);
  if (res[0]!=0) res[0][6]=a20;
  a20=sin(a08);
  a20=(a07*a20);
  a21=(a19+a20);
  a22=(a01*a21);
  a16=(a16+a22);
  a16=(-a16);
  if (res[0]!=0) res[0][7]=a16;
  if (res[0]!=0) res[0][8]=a02;
  if (res[0]!=0) res[0][9]=a02;
  a16=arg[3]? arg[3][1] : 0;
  a22=sin(a16);
  if (res[0]!=0) res[0][10]=a22;
  if (res[0]!=0) res[0][11]=a02;
  a16=cos(a16);
  if (res[0]!=0) res[0][12]=a16;
  a23=arg[4]? arg[4][1] : 0;
  a24=(a16*a23);
  if (res[0]!=0) res[0][13]=a24;
  a25=(a19+a05);
  a26=arg[0]? arg[0][1] : 0;
  a27=arg[0]? arg[0][5] : 0;
  a11=(a11+a27);
  a28=sin(a11);
  a28=(a26*a28);
  a25=(a25-a28);
  a29=(a16*a13);
  a30=(a25-a29);
  a31=(a22*a30);
  a11=cos(a11);
  a11=(a26*a11);
  a32=(a22*a13);
  a32=(a11-a32);
  a33=(a32+a09);
  a34=(a16*a33);
  a31=(a31-a34);
  if (res[0]!=0) res[0][14]=a31;
  a31=(a22*a23);
  a31=(-a31);
  if (res[0]!=0) res[0][15]=a31;
  a29=(a29+a28);
  a35=(a22*a29);
  a36=(a16*a32);
  a35=(a35+a36);
  a35=(-a35);
  if (res[0]!=0) res[0][16]=a35;
  a35=(a20+a29);
  a36=(a22*a35);
  a34=(a34+a36);
  a34=(-a34);
  if (res[0]!=0) res[0][17]=a34;
  if (res[0]!=0) res[0][18]=a02;
  if (res[0]!=0) res[0][19]=a02;
  a34=arg[3]? arg[3][2] : 0;
  a36=sin(a34);
  if (res[0]!=0) res[0][20]=a36;
  if (res[0]!=0) res[0][21]=a02;
  a34=cos(a34);
  if (res[0]!=0) res[0][22]=a34;
  a37=arg[4]? arg[4][2] : 0;
  a38=(a34*a37);
  if (res[0]!=0) res[0][23]=a38;
  a39=(a21+a05);
  a40=arg[0]? arg[0][2] : 0;
  a41=arg[0]? arg[0][6] : 0;
  a42=(a08+a41);
  a43=sin(a42);
  a43=(a40*a43);
  a44=(a39-a43);
  a45=(a34*a13);
  a46=(a44-a45);
  a47=(a36*a46);
  a42=cos(a42);
  a48=(a42*a40);
  a49=(a36*a13);
  a49=(a48-a49);
  a50=(a34*a49);
  a47=(a47-a50);
  if (res[0]!=0) res[0][24]=a47;
  a47=(a36*a37);
  a47=(-a47);
  if (res[0]!=0) res[0][25]=a47;
  if (res[0]!=0) res[0][26]=a02;
  a45=(a45+a43);
  a51=(a36*a45);
  a50=(a50+a51);
  a50=(-a50);
  if (res[0]!=0) res[0][27]=a50;
  if (res[0]!=0) res[0][28]=a02;
  if (res[0]!=0) res[0][29]=a02;
  a50=arg[3]? arg[3][3] : 0;
  a51=sin(a50);
  if (res[0]!=0) res[0][30]=a51;
  if (res[0]!=0) res[0][31]=a02;
  a50=cos(a50);
  if (res[0]!=0) res[0][32]=a50;
  a52=(a50*a03);
  a53=(-a52);
  if (res[0]!=0) res[0][33]=a53;
  a53=arg[2]? arg[2][3] : 0;
  a54=(a51*a53);
  a55=arg[1]? arg[1][3] : 0;
  a56=cos(a55);
  a56=(a07*a56);
  a57=arg[1]? arg[1][2] : 0;
  a58=cos(a57);
  a58=(a10*a58);
  a59=(a51*a13);
  a59=(a58-a59);
  a60=(a56+a59);
  a61=(a50*a60);
  a54=(a54-a61);
  if (res[0]!=0) res[0][34]=a54;
  a03=(a51*a03);
  if (res[0]!=0) res[0][35]=a03;
  if (res[0]!=0) res[0][36]=a02;
  if (res[0]!=0) res[0][37]=a02;
  a54=sin(a57);
  a54=(a10*a54);
  a62=(a50*a13);
  a63=(a54+a62);
  a64=(a51*a63);
  a65=(a50*a59);
  a64=(a64+a65);
  a64=(-a64);
  if (res[0]!=0) res[0][38]=a64;
  a64=sin(a55);
  a64=(a07*a64);
  a65=(a63+a64);
  a66=(a51*a65);
  a61=(a61+a66);
  a61=(-a61);
  if (res[0]!=0) res[0][39]=a61;
  a61=arg[3]? arg[3][4] : 0;
  a66=sin(a61);
  if (res[0]!=0) res[0][40]=a66;
  if (res[0]!=0) res[0][41]=a02;
  a61=cos(a61);
  if (res[0]!=0) res[0][42]=a61;
  a67=(a61*a23);
  a68=(-a67);
  if (res[0]!=0) res[0][43]=a68;
  a68=(a63+a53);
  a57=(a57+a27);
  a69=sin(a57);
  a69=(a26*a69);
  a68=(a68-a69);
  a70=(a61*a13);
  a71=(a68-a70);
  a72=(a66*a71);
  a57=cos(a57);
  a57=(a26*a57);
  a73=(a66*a13);
  a73=(a57-a73);
  a74=(a56+a73);
  a75=(a61*a74);
  a72=(a72-a75);
  if (res[0]!=0) res[0][44]=a72;
  a23=(a66*a23);
  if (res[0]!=0) res[0][45]=a23;
  if (res[0]!=0) res[0][46]=a02;
  if (res[0]!=0) res[0][47]=a02;
  a70=(a70+a69);
  a72=(a66*a70);
  a76=(a61*a73);
  a72=(a72+a76);
  a72=(-a72);
  if (res[0]!=0) res[0][48]=a72;
  a72=(a64+a70);
  a76=(a66*a72);
  a75=(a75+a76);
  a75=(-a75);
  if (res[0]!=0) res[0][49]=a75;
  a75=arg[3]? arg[3][5] : 0;
  a76=sin(a75);
  if (res[0]!=0) res[0][50]=a76;
  if (res[0]!=0) res[0][51]=a02;
  a75=cos(a75);
  if (res[0]!=0) res[0][52]=a75;
  a77=(a75*a37);
  a78=(-a77);
  if (res[0]!=0) res[0][53]=a78;
  a78=(a65+a53);
  a79=(a55+a41);
  a80=sin(a79);
  a80=(a40*a80);
  a81=(a78-a80);
  a82=(a75*a13);
  a83=(a81-a82);
  a84=(a76*a83);
  a79=cos(a79);
  a85=(a79*a40);
  a13=(a76*a13);
  a13=(a85-a13);
  a86=(a75*a13);
  a84=(a84-a86);
  if (res[0]!=0) res[0][54]=a84;
  a37=(a76*a37);
  if (res[0]!=0) res[0][55]=a37;
  if (res[0]!=0) res[0][56]=a02;
  if (res[0]!=0) res[0][57]=a02;
  if (res[0]!=0) res[0][58]=a02;
  a82=(a82+a80);
  a84=(a76*a82);
  a86=(a86+a84);
  a86=(-a86);
  if (res[0]!=0) res[0][59]=a86;
  if (res[0]!=0) res[0][60]=a00;
  if (res[0]!=0) res[0][61]=a02;
  a86=(-a01);
  if (res[0]!=0) res[0][62]=a86;
  if (res[0]!=0) res[0][63]=a06;
  a06=(a01*a15);
  a84=(a00*a05);
  a84=(a06+a84);
  if (res[0]!=0) res[0][64]=a84;
  a04=(-a04);
  if (res[0]!=0) res[0][65]=a04;
  a14=(a01*a14);
  a19=(a00*a19);
  a14=(a14-a19);
  if (res[0]!=0) res[0][66]=a14;
  a21=(a00*a21);
  a06=(a06-a21);
  if (res[0]!=0) res[0][67]=a06;
  if (res[0]!=0) res[0][68]=a02;
  if (res[0]!=0) res[0][69]=a02;
  if (res[0]!=0) res[0][70]=a16;
  if (res[0]!=0) res[0][71]=a02;
  a06=(-a22);
  if (res[0]!=0) res[0][72]=a06;
  if (res[0]!=0) res[0][73]=a31;
  a31=(a22*a33);
  a21=(a16*a30);
  a21=(a31+a21);
  if (res[0]!=0) res[0][74]=a21;
  a24=(-a24);
  if (res[0]!=0) res[0][75]=a24;
  a32=(a22*a32);
  a29=(a16*a29);
  a32=(a32-a29);
  if (res[0]!=0) res[0][76]=a32;
  a35=(a16*a35);
  a31=(a31-a35);
  if (res[0]!=0) res[0][77]=a31;
  if (res[0]!=0) res[0][78]=a02;
  if (res[0]!=0) res[0][79]=a02;
  if (res[0]!=0) res[0][80]=a34;
  if (res[0]!=0) res[0][81]=a02;
  a31=(-a36);
  if (res[0]!=0) res[0][82]=a31;
  if (res[0]!=0) res[0][83]=a47;
  a47=(a36*a49);
  a35=(a34*a46);
  a35=(a47+a35);
  if (res[0]!=0) res[0][84]=a35;
  a38=(-a38);
  if (res[0]!=0) res[0][85]=a38;
  if (res[0]!=0) res[0][86]=a02;
  a45=(a34*a45);
  a47=(a47-a45);
  if (res[0]!=0) res[0][87]=a47;
  if (res[0]!=0) res[0][88]=a02;
  if (res[0]!=0) res[0][89]=a02;
  if (res[0]!=0) res[0][90]=a50;
  if (res[0]!=0) res[0][91]=a02;
  a47=(-a51);
  if (res[0]!=0) res[0][92]=a47;
  if (res[0]!=0) res[0][93]=a03;
  a03=(a51*a60);
  a45=(a50*a53);
  a45=(a03+a45);
  if (res[0]!=0) res[0][94]=a45;
  if (res[0]!=0) res[0][95]=a52;
  if (res[0]!=0) res[0][96]=a02;
  if (res[0]!=0) res[0][97]=a02;
  a59=(a51*a59);
  a63=(a50*a63);
  a59=(a59-a63);
  if (res[0]!=0) res[0][98]=a59;
  a65=(a50*a65);
  a03=(a03-a65);
  if (res[0]!=0) res[0][99]=a03;
  if (res[0]!=0) res[0][100]=a61;
  if (res[0]!=0) res[0][101]=a02;
  a03=(-a66);
  if (res[0]!=0) res[0][102]=a03;
  if (res[0]!=0) res[0][103]=a23;
  a23=(a66*a74);
  a65=(a61*a71);
  a65=(a23+a65);
  if (res[0]!=0) res[0][104]=a65;
  if (res[0]!=0) res[0][105]=a67;
  if (res[0]!=0) res[0][106]=a02;
  if (res[0]!=0) res[0][107]=a02;
  a73=(a66*a73);
  a70=(a61*a70);
  a73=(a73-a70);
  if (res[0]!=0) res[0][108]=a73;
  a72=(a61*a72);
  a23=(a23-a72);
  if (res[0]!=0) res[0][109]=a23;
  if (res[0]!=0) res[0][110]=a75;
  if (res[0]!=0) res[0][111]=a02;
  a23=(-a76);
  if (res[0]!=0) res[0][112]=a23;
  if (res[0]!=0) res[0][113]=a37;
  a37=(a76*a13);
  a72=(a75*a83);
  a72=(a37+a72);
  if (res[0]!=0) res[0][114]=a72;
  if (res[0]!=0) res[0][115]=a77;
  if (res[0]!=0) res[0][116]=a02;
  if (res[0]!=0) res[0][117]=a02;
  if (res[0]!=0) res[0][118]=a02;
  a82=(a75*a82);
  a37=(a37-a82);
  if (res[0]!=0) res[0][119]=a37;
  if (res[0]!=0) res[0][120]=a02;
  a37=1.;
  if (res[0]!=0) res[0][121]=a37;
  if (res[0]!=0) res[0][122]=a02;
  a82=(-a05);
  if (res[0]!=0) res[0][123]=a82;
  if (res[0]!=0) res[0][124]=a02;
  if (res[0]!=0) res[0][125]=a15;
  if (res[0]!=0) res[0][126]=a02;
  if (res[0]!=0) res[0][127]=a02;
  if (res[0]!=0) res[0][128]=a02;
  if (res[0]!=0) res[0][129]=a02;
  if (res[0]!=0) res[0][130]=a02;
  if (res[0]!=0) res[0][131]=a37;
  if (res[0]!=0) res[0][132]=a02;
  a30=(-a30);
  if (res[0]!=0) res[0][133]=a30;
  if (res[0]!=0) res[0][134]=a02;
  if (res[0]!=0) res[0][135]=a33;
  if (res[0]!=0) res[0][136]=a02;
  if (res[0]!=0) res[0][137]=a02;
  if (res[0]!=0) res[0][138]=a02;
  if (res[0]!=0) res[0][139]=a02;
  if (res[0]!=0) res[0][140]=a02;
  if (res[0]!=0) res[0][141]=a37;
  if (res[0]!=0) res[0][142]=a02;
  a46=(-a46);
  if (res[0]!=0) res[0][143]=a46;
  if (res[0]!=0) res[0][144]=a02;
  if (res[0]!=0) res[0][145]=a49;
  if (res[0]!=0) res[0][146]=a02;
  if (res[0]!=0) res[0][147]=a02;
  if (res[0]!=0) res[0][148]=a02;
  if (res[0]!=0) res[0][149]=a02;
  if (res[0]!=0) res[0][150]=a02;
  if (res[0]!=0) res[0][151]=a37;
  if (res[0]!=0) res[0][152]=a02;
  a49=(-a53);
  if (res[0]!=0) res[0][153]=a49;
  if (res[0]!=0) res[0][154]=a02;
  if (res[0]!=0) res[0][155]=a60;
  if (res[0]!=0) res[0][156]=a02;
  if (res[0]!=0) res[0][157]=a02;
  if (res[0]!=0) res[0][158]=a02;
  if (res[0]!=0) res[0][159]=a02;
  if (res[0]!=0) res[0][160]=a02;
  if (res[0]!=0) res[0][161]=a37;
  if (res[0]!=0) res[0][162]=a02;
  a71=(-a71);
  if (res[0]!=0) res[0][163]=a71;
  if (res[0]!=0) res[0][164]=a02;
  if (res[0]!=0) res[0][165]=a74;
  if (res[0]!=0) res[0][166]=a02;
  if (res[0]!=0) res[0][167]=a02;
  if (res[0]!=0) res[0][168]=a02;
  if (res[0]!=0) res[0][169]=a02;
  if (res[0]!=0) res[0][170]=a02;
  if (res[0]!=0) res[0][171]=a37;
  if (res[0]!=0) res[0][172]=a02;
  a83=(-a83);
  if (res[0]!=0) res[0][173]=a83;
  if (res[0]!=0) res[0][174]=a02;
  if (res[0]!=0) res[0][175]=a13;
  if (res[0]!=0) res[0][176]=a02;
  if (res[0]!=0) res[0][177]=a02;
  if (res[0]!=0) res[0][178]=a02;
  if (res[0]!=0) res[0][179]=a02;
  if (res[0]!=0) res[0][180]=a02;
  if (res[0]!=0) res[0][181]=a02;
  if (res[0]!=0) res[0][182]=a02;
  if (res[0]!=0) res[0][183]=a02;
  if (res[0]!=0) res[0][184]=a02;
  if (res[0]!=0) res[0][185]=a02;
  if (res[0]!=0) res[0][186]=a02;
  if (res[0]!=0) res[0][187]=a37;
  if (res[0]!=0) res[0][188]=a02;
  if (res[0]!=0) res[0][189]=a37;
  a13=arg[7]? arg[7][0] : 0;
  a83=6.;
  a74=arg[7]? arg[7][1] : 0;
  a83=(a83*a74);
  a83=(a13+a83);
  a71=arg[6]? arg[6][0] : 0;
  a60=(a83*a71);
  a60=(-a60);
  if (res[1]!=0) res[1][0]=a60;
  a60=arg[6]? arg[6][1] : 0;
  a49=(a83*a60);
  a49=(-a49);
  if (res[1]!=0) res[1][1]=a49;
  a49=arg[6]? arg[6][2] : 0;
  a83=(a83*a49);
  a83=(-a83);
  if (res[1]!=0) res[1][2]=a83;
  a83=5.0000000000000000e-01;
  a46=(a83*a13);
  a78=(a39+a78);
  a33=-2.5000000000000000e-01;
  a39=(a39-a53);
  a39=(a39-a54);
  a39=(a39-a62);
  a39=(a39-a64);
  a30=casadi_sq(a39);
  a33=(a33*a30);
  a30=arg[4]? arg[4][3] : 0;
  a15=casadi_sq(a30);
  a33=(a33/a15);
  a37=(a37+a33);
  a37=sqrt(a37);
  a37=(2.*a37);
  a08=(a83*a08);
  a08=(a41+a08);
  a55=(a83*a55);
  a08=(a08+a55);
  a55=cos(a41);
  a55=(a07*a55);
  a55=(a40-a55);
  a33=casadi_sq(a55);
  a41=sin(a41);
  a15=casadi_sq(a41);
  a82=casadi_sq(a07);
  a15=(a15*a82);
  a33=(a33+a15);
  a33=sqrt(a33);
  a33=(a26/a33);
  a15=sin(a27);
  a15=(a26*a15);
  a15=(-a15);
  a82=cos(a27);
  a26=(a26*a82);
  a10=(a10-a26);
  a15=atan2(a15,a10);
  a27=(a27-a15);
  a27=sin(a27);
  a33=(a33*a27);
  a33=asin(a33);
  a08=(a08+a33);
  a41=(a41*a07);
  a41=atan2(a41,a55);
  a08=(a08+a41);
  a41=sin(a08);
  a55=arg[5]? arg[5][0] : 0;
  a07=(a41*a55);
  a33=(a37*a07);
  a78=(a78+a33);
  a39=(a39/a30);
  a30=arg[5]? arg[5][1] : 0;
  a33=(a39*a30);
  a78=(a78+a33);
  a08=cos(a08);
  a33=arg[5]? arg[5][2] : 0;
  a27=(a08*a33);
  a15=(a37*a27);
  a78=(a78-a15);
  a78=(a46*a78);
  a15=(a78*a60);
  a10=(a74*a60);
  a26=(a25*a10);
  a15=(a15+a26);
  a26=(a44*a10);
  a15=(a15+a26);
  a26=(a68*a10);
  a15=(a15+a26);
  a26=(a81*a10);
  a15=(a15+a26);
  a17=(a17+a05);
  a05=(a17*a10);
  a15=(a15+a05);
  a62=(a62+a53);
  a53=(a10*a62);
  a15=(a15+a53);
  a37=(a37*a30);
  a27=(a39*a27);
  a37=(a37+a27);
  a39=(a39*a07);
  a37=(a37-a39);
  a46=(a37*a46);
  a46=(a46*a49);
  a15=(a15-a46);
  if (res[1]!=0) res[1][3]=a15;
  a15=(a09+a12);
  a46=(a15*a74);
  a46=(a46*a49);
  a78=(a78*a71);
  a39=(a74*a71);
  a25=(a39*a25);
  a78=(a78+a25);
  a44=(a39*a44);
  a78=(a78+a44);
  a68=(a39*a68);
  a78=(a78+a68);
  a81=(a39*a81);
  a78=(a78+a81);
  a17=(a39*a17);
  a78=(a78+a17);
  a62=(a39*a62);
  a78=(a78+a62);
  a46=(a46-a78);
  a78=(a56+a58);
  a62=(a78*a74);
  a62=(a62*a49);
  a46=(a46+a62);
  a09=(a11+a09);
  a62=(a09*a74);
  a62=(a62*a49);
  a46=(a46+a62);
  a56=(a56+a57);
  a62=(a56*a74);
  a62=(a62*a49);
  a46=(a46+a62);
  a08=(a08*a55);
  a41=(a41*a33);
  a08=(a08+a41);
  a41=(a08*a13);
  a41=(a41*a49);
  a46=(a46-a41);
  a42=(a42*a74);
  a42=(a42*a49);
  a42=(a42*a40);
  a46=(a46+a42);
  a79=(a79*a74);
  a79=(a79*a49);
  a79=(a79*a40);
  a46=(a46+a79);
  if (res[1]!=0) res[1][4]=a46;
  a08=(a08*a13);
  a08=(a08*a60);
  a60=(a15*a10);
  a46=(a78*a10);
  a60=(a60+a46);
  a46=(a09*a10);
  a60=(a60+a46);
  a46=(a56*a10);
  a60=(a60+a46);
  a46=(a48*a10);
  a60=(a60+a46);
  a10=(a85*a10);
  a60=(a60+a10);
  a08=(a08-a60);
  a83=(a83*a37);
  a83=(a83*a13);
  a83=(a83*a71);
  a08=(a08+a83);
  if (res[1]!=0) res[1][5]=a08;
  a08=arg[8]? arg[8][0] : 0;
  a83=(a39*a28);
  a08=(a08+a83);
  a83=(a39*a18);
  a08=(a08+a83);
  a83=(a74*a49);
  a11=(a83*a11);
  a08=(a08+a11);
  a12=(a83*a12);
  a08=(a08+a12);
  if (res[1]!=0) res[1][6]=a08;
  a15=(a15*a49);
  a09=(a09*a49);
  a15=(a15+a09);
  a48=(a48*a49);
  a15=(a15+a48);
  a43=(a43*a71);
  a15=(a15+a43);
  a28=(a20+a28);
  a28=(a71*a28);
  a15=(a15+a28);
  a20=(a20+a18);
  a20=(a71*a20);
  a15=(a15+a20);
  a15=(a74*a15);
  if (res[1]!=0) res[1][7]=a15;
  a15=arg[8]? arg[8][1] : 0;
  a20=(a39*a54);
  a15=(a15+a20);
  a39=(a39*a69);
  a15=(a15+a39);
  a58=(a83*a58);
  a15=(a15+a58);
  a83=(a83*a57);
  a15=(a15+a83);
  if (res[1]!=0) res[1][8]=a15;
  a78=(a78*a49);
  a56=(a56*a49);
  a78=(a78+a56);
  a85=(a85*a49);
  a78=(a78+a85);
  a80=(a80*a71);
  a78=(a78+a80);
  a54=(a54+a64);
  a54=(a71*a54);
  a78=(a78+a54);
  a64=(a64+a69);
  a71=(a71*a64);
  a78=(a78+a71);
  a74=(a74*a78);
  if (res[1]!=0) res[1][9]=a74;
  if (res[2]!=0) res[2][0]=a01;
  if (res[2]!=0) res[2][1]=a02;
  if (res[2]!=0) res[2][2]=a00;
  if (res[2]!=0) res[2][3]=a22;
  if (res[2]!=0) res[2][4]=a02;
  if (res[2]!=0) res[2][5]=a16;
  if (res[2]!=0) res[2][6]=a36;
  if (res[2]!=0) res[2][7]=a02;
  if (res[2]!=0) res[2][8]=a34;
  if (res[2]!=0) res[2][9]=a51;
  if (res[2]!=0) res[2][10]=a02;
  if (res[2]!=0) res[2][11]=a50;
  if (res[2]!=0) res[2][12]=a66;
  if (res[2]!=0) res[2][13]=a02;
  if (res[2]!=0) res[2][14]=a61;
  if (res[2]!=0) res[2][15]=a76;
  if (res[2]!=0) res[2][16]=a02;
  if (res[2]!=0) res[2][17]=a75;
  if (res[3]!=0) res[3][0]=a00;
  if (res[3]!=0) res[3][1]=a02;
  if (res[3]!=0) res[3][2]=a86;
  if (res[3]!=0) res[3][3]=a16;
  if (res[3]!=0) res[3][4]=a02;
  if (res[3]!=0) res[3][5]=a06;
  if (res[3]!=0) res[3][6]=a34;
  if (res[3]!=0) res[3][7]=a02;
  if (res[3]!=0) res[3][8]=a31;
  if (res[3]!=0) res[3][9]=a50;
  if (res[3]!=0) res[3][10]=a02;
  if (res[3]!=0) res[3][11]=a47;
  if (res[3]!=0) res[3][12]=a61;
  if (res[3]!=0) res[3][13]=a02;
  if (res[3]!=0) res[3][14]=a03;
  if (res[3]!=0) res[3][15]=a75;
  if (res[3]!=0) res[3][16]=a02;
  if (res[3]!=0) res[3][17]=a23;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_traction(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_traction_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_traction_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_traction_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_traction_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_traction_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int full_traction_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real full_traction_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_traction_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "y";
    case 5: return "cg";
    case 6: return "u";
    case 7: return "loads";
    case 8: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_traction_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "b";
    case 2: return "normal";
    case 3: return "tangent";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_traction_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    case 5: return casadi_s1;
    case 6: return casadi_s1;
    case 7: return casadi_s4;
    case 8: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_traction_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    case 1: return casadi_s5;
    case 2: return casadi_s8;
    case 3: return casadi_s8;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_traction_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_traction_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* grip_A:(N[3],T[3],friction,face_friction,cohesion)->(rows[9],limits[3],margins[6]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[3]? arg[3][0] : 0;
  a02=(a00*a01);
  a03=arg[1]? arg[1][0] : 0;
  a02=(a02-a03);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00*a01);
  a02=(a03+a02);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a00;
  a02=arg[4]? arg[4][0] : 0;
  a04=arg[1]? arg[1][1] : 0;
  a05=(a02-a04);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[2]? arg[2][0] : 0;
  a08=(a06*a07);
  a05=(a05+a08);
  if (res[0]!=0) res[0][3]=a05;
  a05=(a04+a02);
  a08=(a06*a07);
  a05=(a05+a08);
  if (res[0]!=0) res[0][4]=a05;
  if (res[0]!=0) res[0][5]=a06;
  a05=arg[1]? arg[1][2] : 0;
  a08=(a02-a05);
  a09=arg[0]? arg[0][2] : 0;
  a10=(a09*a07);
  a08=(a08+a10);
  if (res[0]!=0) res[0][6]=a08;
  a08=(a05+a02);
  a10=(a09*a07);
  a08=(a08+a10);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a09;
  a08=(a00*a01);
  if (res[1]!=0) res[1][0]=a08;
  a08=0.;
  a10=(a06<=a08);
  a10=(!a10);
  a11=(a06*a07);
  a11=(a02+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a09<=a08);
  a10=(!a10);
  a11=(a09*a07);
  a11=(a02+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][2]=a10;
  a01=(a00*a01);
  a03=casadi_fabs(a03);
  a01=(a01-a03);
  if (res[2]!=0) res[2][0]=a01;
  if (res[2]!=0) res[2][1]=a00;
  a00=(a06<=a08);
  a00=(!a00);
  a01=(a06*a07);
  a01=(a02+a01);
  a00=(a00?a01:0);
  a04=casadi_fabs(a04);
  a00=(a00-a04);
  if (res[2]!=0) res[2][2]=a00;
  if (res[2]!=0) res[2][3]=a06;
  a08=(a09<=a08);
  a08=(!a08);
  a07=(a09*a07);
  a02=(a02+a07);
  a08=(a08?a02:0);
  a05=casadi_fabs(a05);
  a08=(a08-a05);
  if (res[2]!=0) res[2][4]=a08;
  if (res[2]!=0) res[2][5]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int grip_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void grip_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void grip_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void grip_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int grip_A_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int grip_A_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real grip_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int grip_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_grip_A:(N[3x4096],T[3x4096],friction[1x4096],face_friction[1x4096],cohesion[1x4096])->(rows[9x4096],limits[3x4096],margins[6x4096]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_grip_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_grip_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_A_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_A_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_grip_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_grip_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* map128_grip_A:(N[3x128],T[3x128],friction[1x128],face_friction[1x128],cohesion[1x128])->(rows[9x128],limits[3x128],margins[6x128]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f14(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_grip_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_grip_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_grip_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_grip_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_A_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_A_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_grip_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s18;
    case 1: return casadi_s16;
    case 2: return casadi_s19;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_grip_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* grip_B:(N[3],T[3],friction,face_friction,cohesion)->(rows[9],limits[3],margins[6]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=(a00-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a01+a00);
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a03;
  a02=arg[0]? arg[0][1] : 0;
  a05=arg[3]? arg[3][0] : 0;
  a06=(a02*a05);
  a07=arg[1]? arg[1][1] : 0;
  a06=(a06-a07);
  if (res[0]!=0) res[0][3]=a06;
  a06=(a02*a05);
  a06=(a07+a06);
  if (res[0]!=0) res[0][4]=a06;
  if (res[0]!=0) res[0][5]=a02;
  a06=arg[1]? arg[1][2] : 0;
  a08=(a00-a06);
  a09=arg[0]? arg[0][2] : 0;
  a10=(a09*a04);
  a08=(a08+a10);
  if (res[0]!=0) res[0][6]=a08;
  a08=(a06+a00);
  a10=(a09*a04);
  a08=(a08+a10);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a09;
  a08=0.;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a02*a05);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a09<=a08);
  a10=(!a10);
  a11=(a09*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][2]=a10;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  a01=casadi_fabs(a01);
  a10=(a10-a01);
  if (res[2]!=0) res[2][0]=a10;
  if (res[2]!=0) res[2][1]=a03;
  a05=(a02*a05);
  a07=casadi_fabs(a07);
  a05=(a05-a07);
  if (res[2]!=0) res[2][2]=a05;
  if (res[2]!=0) res[2][3]=a02;
  a08=(a09<=a08);
  a08=(!a08);
  a04=(a09*a04);
  a00=(a00+a04);
  a08=(a08?a00:0);
  a06=casadi_fabs(a06);
  a08=(a08-a06);
  if (res[2]!=0) res[2][4]=a08;
  if (res[2]!=0) res[2][5]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f15(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int grip_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void grip_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void grip_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void grip_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int grip_B_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int grip_B_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real grip_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int grip_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_grip_B:(N[3x4096],T[3x4096],friction[1x4096],face_friction[1x4096],cohesion[1x4096])->(rows[9x4096],limits[3x4096],margins[6x4096]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f16(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_grip_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_grip_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_B_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_B_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_grip_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_grip_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* map128_grip_B:(N[3x128],T[3x128],friction[1x128],face_friction[1x128],cohesion[1x128])->(rows[9x128],limits[3x128],margins[6x128]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f17(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_grip_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_grip_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_grip_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_grip_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_B_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_B_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_grip_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s18;
    case 1: return casadi_s16;
    case 2: return casadi_s19;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_grip_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* grip_C:(N[3],T[3],friction,face_friction,cohesion)->(rows[9],limits[3],margins[6]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=(a00-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a01+a00);
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a03;
  a02=arg[1]? arg[1][1] : 0;
  a05=(a00-a02);
  a06=arg[0]? arg[0][1] : 0;
  a07=(a06*a04);
  a05=(a05+a07);
  if (res[0]!=0) res[0][3]=a05;
  a05=(a02+a00);
  a07=(a06*a04);
  a05=(a05+a07);
  if (res[0]!=0) res[0][4]=a05;
  if (res[0]!=0) res[0][5]=a06;
  a05=arg[0]? arg[0][2] : 0;
  a07=arg[3]? arg[3][0] : 0;
  a08=(a05*a07);
  a09=arg[1]? arg[1][2] : 0;
  a08=(a08-a09);
  if (res[0]!=0) res[0][6]=a08;
  a08=(a05*a07);
  a08=(a09+a08);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a05;
  a08=0.;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a06<=a08);
  a10=(!a10);
  a11=(a06*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a05*a07);
  if (res[1]!=0) res[1][2]=a10;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  a01=casadi_fabs(a01);
  a10=(a10-a01);
  if (res[2]!=0) res[2][0]=a10;
  if (res[2]!=0) res[2][1]=a03;
  a08=(a06<=a08);
  a08=(!a08);
  a04=(a06*a04);
  a00=(a00+a04);
  a08=(a08?a00:0);
  a02=casadi_fabs(a02);
  a08=(a08-a02);
  if (res[2]!=0) res[2][2]=a08;
  if (res[2]!=0) res[2][3]=a06;
  a07=(a05*a07);
  a09=casadi_fabs(a09);
  a07=(a07-a09);
  if (res[2]!=0) res[2][4]=a07;
  if (res[2]!=0) res[2][5]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f18(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int grip_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void grip_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void grip_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void grip_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int grip_C_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int grip_C_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real grip_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int grip_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_grip_C:(N[3x4096],T[3x4096],friction[1x4096],face_friction[1x4096],cohesion[1x4096])->(rows[9x4096],limits[3x4096],margins[6x4096]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f18(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f19(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_grip_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_grip_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_C_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_C_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_grip_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_grip_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* map128_grip_C:(N[3x128],T[3x128],friction[1x128],face_friction[1x128],cohesion[1x128])->(rows[9x128],limits[3x128],margins[6x128]) */
static int casadi_f20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f18(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f20(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_grip_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_grip_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_grip_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_grip_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_C_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_C_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_grip_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s18;
    case 1: return casadi_s16;
    case 2: return casadi_s19;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_grip_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* face_force:(n,t,cos_face,sin_face,sign)->(push,fz) */
static int casadi_f21(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[4]? arg[4][0] : 0;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[3]? arg[3][0] : 0;
  a3=(a1*a2);
  a4=arg[2]? arg[2][0] : 0;
  a5=arg[1]? arg[1][0] : 0;
  a6=(a4*a5);
  a6=(a6*a0);
  a3=(a3+a6);
  a3=(a0*a3);
  a3=(-a3);
  if (res[0]!=0) res[0][0]=a3;
  a4=(a4*a1);
  a2=(a2*a5);
  a2=(a2*a0);
  a4=(a4-a2);
  if (res[1]!=0) res[1][0]=a4;
  return 0;
}

CASADI_SYMBOL_EXPORT int face_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f21(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int face_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void face_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void face_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void face_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int face_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int face_force_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real face_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* face_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "n";
    case 1: return "t";
    case 2: return "cos_face";
    case 3: return "sin_face";
    case 4: return "sign";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* face_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "push";
    case 1: return "fz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* face_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* face_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int face_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int face_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_face_force:(n[1x4096],t[1x4096],cos_face[1x4096],sin_face[1x4096],sign[1x4096])->(push[1x4096],fz[1x4096]) */
static int casadi_f22(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+2;
  for (i=0; i<2; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=1;
    if (arg1[1]) arg1[1]+=1;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=1;
    if (res1[1]) res1[1]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_face_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f22(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_face_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_face_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_face_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_face_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_face_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_face_force_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real map4096_face_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_face_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "n";
    case 1: return "t";
    case 2: return "cos_face";
    case 3: return "sin_face";
    case 4: return "sign";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_face_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "push";
    case 1: return "fz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_face_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s13;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_face_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s13;
    case 1: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_face_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_face_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7*sizeof(casadi_real);
  return 0;
}

/* map128_face_force:(n[1x128],t[1x128],cos_face[1x128],sin_face[1x128],sign[1x128])->(push[1x128],fz[1x128]) */
static int casadi_f23(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+2;
  for (i=0; i<2; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=1;
    if (arg1[1]) arg1[1]+=1;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=1;
    if (res1[1]) res1[1]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_face_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f23(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_face_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_face_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_face_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_face_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_face_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_face_force_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real map128_face_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_face_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "n";
    case 1: return "t";
    case 2: return "cos_face";
    case 3: return "sin_face";
    case 4: return "sign";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_face_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "push";
    case 1: return "fz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_face_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s17;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_face_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s17;
    case 1: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_face_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_face_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7*sizeof(casadi_real);
  return 0;
}

/* pose_rows:(c[5],geom[7],h[3],alpha[3])->(theta[4],psi,status) */
static int casadi_f24(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[0]? arg[0][1] : 0;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[2]? arg[2][1] : 0;
  a1=(a1-a2);
  a3=arg[1]? arg[1][4] : 0;
  a4=arg[3]? arg[3][0] : 0;
  a5=cos(a4);
  a6=arg[3]? arg[3][1] : 0;
  a7=cos(a6);
  a5=(a5-a7);
  a5=(a3*a5);
  a1=(a1+a5);
  a5=arg[0]? arg[0][0] : 0;
  a1=(a1/a5);
  a5=asin(a1);
  a0=(a0+a5);
  a5=(-a0);
  if (res[0]!=0) res[0][0]=a5;
  a5=arg[1]? arg[1][5] : 0;
  a5=(a0-a5);
  a8=(-a5);
  if (res[0]!=0) res[0][1]=a8;
  a8=arg[0]? arg[0][3] : 0;
  a9=arg[1]? arg[1][1] : 0;
  a5=sin(a5);
  a9=(a9*a5);
  a9=(a9-a2);
  a2=arg[2]? arg[2][2] : 0;
  a9=(a9+a2);
  a2=arg[3]? arg[3][2] : 0;
  a5=cos(a2);
  a7=(a7-a5);
  a3=(a3*a7);
  a9=(a9-a3);
  a3=arg[0]? arg[0][2] : 0;
  a9=(a9/a3);
  a3=asin(a9);
  a7=(a8-a3);
  a5=-3.1415926535897931e+00;
  a7=(a7+a5);
  a5=(-a7);
  if (res[0]!=0) res[0][2]=a5;
  a5=arg[1]? arg[1][6] : 0;
  a7=(a7+a5);
  a7=(-a7);
  if (res[0]!=0) res[0][3]=a7;
  a7=arg[0]? arg[0][4] : 0;
  a3=(a3-a8);
  a7=(a7-a3);
  a7=(a7-a0);
  if (res[1]!=0) res[1][0]=a7;
  a1=casadi_fabs(a1);
  a7=1.;
  a1=(a1<=a7);
  a1=(!a1);
  a1=(a1?a7:0);
  a9=casadi_fabs(a9);
  a9=(a9<=a7);
  a9=(!a9);
  a7=2.;
  a9=(a9?a7:0);
  a1=(a1+a9);
  a4=casadi_fabs(a4);
  a9=1.5707963267948966e+00;
  a4=(a4<=a9);
  a6=casadi_fabs(a6);
  a6=(a6<=a9);
  a4=(a4&&a6);
  a2=casadi_fabs(a2);
  a2=(a2<=a9);
  a4=(a4&&a2);
  a4=(!a4);
  a2=4.;
  a4=(a4?a2:0);
  a1=(a1+a4);
  if (res[2]!=0) res[2][0]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f24(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pose_rows_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pose_rows_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pose_rows_incref(void) {
}

CASADI_SYMBOL_EXPORT void pose_rows_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real pose_rows_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s20;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pose_rows_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_pose_rows:(c[5x4096],geom[7x4096],h[3x4096],alpha[3x4096])->(theta[4x4096],psi[1x4096],status[1x4096]) */
static int casadi_f25(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+4;
  for (i=0; i<4; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=5;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f25(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_pose_rows_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_pose_rows_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_pose_rows_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_pose_rows_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int map4096_pose_rows_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_pose_rows_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_pose_rows_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_pose_rows_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_pose_rows_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s21;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_pose_rows_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 10;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 10*sizeof(casadi_real);
  return 0;
}

/* map128_pose_rows:(c[5x128],geom[7x128],h[3x128],alpha[3x128])->(theta[4x128],psi[1x128],status[1x128]) */
static int casadi_f26(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+4;
  for (i=0; i<4; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=5;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_pose_rows(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f26(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_pose_rows_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_pose_rows_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_pose_rows_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_pose_rows_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_pose_rows_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int map128_pose_rows_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_pose_rows_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_pose_rows_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_pose_rows_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_pose_rows_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s24;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_pose_rows_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_pose_rows_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 10;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_pose_rows_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 10*sizeof(casadi_real);
  return 0;
}

/* pose_rows_consts:(geom[7])->(c[5]) */
static int casadi_f27(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[0]? arg[0][0] : 0;
  a1=arg[0]? arg[0][1] : 0;
  a2=arg[0]? arg[0][5] : 0;
  a3=cos(a2);
  a3=(a1*a3);
  a0=(a0-a3);
  a3=casadi_sq(a0);
  a2=sin(a2);
  a4=casadi_sq(a2);
  a5=casadi_sq(a1);
  a4=(a4*a5);
  a3=(a3+a4);
  a3=sqrt(a3);
  if (res[0]!=0) res[0][0]=a3;
  a2=(a2*a1);
  a2=(-a2);
  a2=atan2(a2,a0);
  if (res[0]!=0) res[0][1]=a2;
  a2=arg[0]? arg[0][2] : 0;
  a0=arg[0]? arg[0][3] : 0;
  a1=arg[0]? arg[0][6] : 0;
  a3=cos(a1);
  a3=(a0*a3);
  a2=(a2-a3);
  a3=casadi_sq(a2);
  a4=sin(a1);
  a5=casadi_sq(a4);
  a6=casadi_sq(a0);
  a5=(a5*a6);
  a3=(a3+a5);
  a3=sqrt(a3);
  if (res[0]!=0) res[0][2]=a3;
  a4=(a4*a0);
  a4=atan2(a4,a2);
  if (res[0]!=0) res[0][3]=a4;
  a4=-3.1415926535897931e+00;
  a1=(a1+a4);
  if (res[0]!=0) res[0][4]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f27(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pose_rows_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pose_rows_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pose_rows_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void pose_rows_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_consts_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pose_rows_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s20;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pose_rows_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_centre:(c[11],geom[7],h[3],alpha[3],loads[3],spring[3])->(theta[4],psi,M_k,Z[3],status) */
static int casadi_f28(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[2]? arg[2][1] : 0;
  a01=(a01-a02);
  a03=arg[1]? arg[1][4] : 0;
  a04=arg[3]? arg[3][0] : 0;
  a05=cos(a04);
  a06=arg[3]? arg[3][1] : 0;
  a07=cos(a06);
  a05=(a05-a07);
  a05=(a03*a05);
  a01=(a01+a05);
  a05=arg[0]? arg[0][0] : 0;
  a01=(a01/a05);
  a05=asin(a01);
  a00=(a00+a05);
  a05=(-a00);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[1]? arg[1][5] : 0;
  a08=(a00-a05);
  a09=(-a08);
  if (res[0]!=0) res[0][1]=a09;
  a09=arg[0]? arg[0][3] : 0;
  a10=arg[1]? arg[1][1] : 0;
  a08=sin(a08);
  a08=(a10*a08);
  a08=(a08-a02);
  a02=arg[2]? arg[2][2] : 0;
  a08=(a08+a02);
  a02=arg[3]? arg[3][2] : 0;
  a11=cos(a02);
  a07=(a07-a11);
  a03=(a03*a07);
  a08=(a08-a03);
  a03=arg[0]? arg[0][2] : 0;
  a08=(a08/a03);
  a03=asin(a08);
  a07=(a09-a03);
  a11=-3.1415926535897931e+00;
  a07=(a07+a11);
  a11=(-a07);
  if (res[0]!=0) res[0][2]=a11;
  a11=arg[1]? arg[1][6] : 0;
  a11=(a07+a11);
  a12=(-a11);
  if (res[0]!=0) res[0][3]=a12;
  a12=arg[0]? arg[0][4] : 0;
  a03=(a03-a09);
  a12=(a12-a03);
  a12=(a12-a00);
  if (res[1]!=0) res[1][0]=a12;
  a03=arg[0]? arg[0][7] : 0;
  a09=0.;
  a13=arg[5]? arg[5][0] : 0;
  a14=arg[0]? arg[0][6] : 0;
  a15=arg[0]? arg[0][5] : 0;
  a12=(a12-a15);
  a15=arg[5]? arg[5][1] : 0;
  a12=(a12*a15);
  a14=(a14?a12:0);
  a13=(a13+a14);
  a14=casadi_fmax(a09,a13);
  a03=(a03?a14:0);
  a14=arg[0]? arg[0][8] : 0;
  a14=(a14?a13:0);
  a03=(a03+a14);
  if (res[2]!=0) res[2][0]=a03;
  a11=cos(a11);
  a14=arg[1]? arg[1][3] : 0;
  a13=(a11*a14);
  a12=(a13*a03);
  a15=arg[1]? arg[1][0] : 0;
  a16=cos(a00);
  a15=(a15*a16);
  a16=arg[1]? arg[1][2] : 0;
  a07=cos(a07);
  a16=(a16*a07);
  a07=arg[4]? arg[4][1] : 0;
  a17=(a16*a07);
  a18=(a15*a17);
  a19=(a13*a07);
  a05=(a05-a00);
  a05=cos(a05);
  a10=(a10*a05);
  a05=(a19*a10);
  a18=(a18+a05);
  a19=(a15*a19);
  a18=(a18-a19);
  a19=(a17*a10);
  a18=(a18-a19);
  a19=(a12+a18);
  a05=(a16*a03);
  a19=(a19-a05);
  a00=arg[0]? arg[0][9] : 0;
  a20=(a00*a10);
  a19=(a19+a20);
  a20=(a10*a03);
  a19=(a19+a20);
  a20=(a16*a10);
  a21=arg[4]? arg[4][0] : 0;
  a22=(a20*a21);
  a19=(a19-a22);
  a22=(a15*a16);
  a20=(a22-a20);
  a10=(a13*a10);
  a20=(a20+a10);
  a10=(a13*a15);
  a20=(a20-a10);
  a19=(a19/a20);
  if (res[3]!=0) res[3][0]=a19;
  a05=(a05+a18);
  a05=(a05-a12);
  a22=(a22*a21);
  a05=(a05+a22);
  a22=(a15*a00);
  a05=(a05-a22);
  a15=(a15*a03);
  a05=(a05-a15);
  a05=(a05/a20);
  if (res[3]!=0) res[3][1]=a05;
  a21=(a11*a21);
  a21=(a21*a14);
  a00=(a00+a17);
  a00=(a00+a03);
  a21=(a21-a00);
  a11=(a11*a07);
  a11=(a11*a14);
  a21=(a21+a11);
  a13=(a13-a16);
  a21=(a21/a13);
  if (res[3]!=0) res[3][2]=a21;
  a01=casadi_fabs(a01);
  a13=1.;
  a01=(a01<=a13);
  a01=(!a01);
  a01=(a01?a13:0);
  a08=casadi_fabs(a08);
  a08=(a08<=a13);
  a08=(!a08);
  a13=2.;
  a08=(a08?a13:0);
  a01=(a01+a08);
  a04=casadi_fabs(a04);
  a08=1.5707963267948966e+00;
  a04=(a04<=a08);
  a06=casadi_fabs(a06);
  a06=(a06<=a08);
  a04=(a04&&a06);
  a02=casadi_fabs(a02);
  a02=(a02<=a08);
  a04=(a04&&a02);
  a04=(!a04);
  a02=4.;
  a04=(a04?a02:0);
  a01=(a01+a04);
  a04=8.;
  a19=(a19<a09);
  a04=(a04*a19);
  a19=16.;
  a05=(a05<a09);
  a19=(a19*a05);
  a04=(a04+a19);
  a19=32.;
  a21=(a21<a09);
  a19=(a19*a21);
  a04=(a04+a19);
  a01=(a01+a04);
  a04=arg[0]? arg[0][10] : 0;
  a01=(a01+a04);
  if (res[4]!=0) res[4][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f28(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_centre_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s27;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_reactions_rows_centre:(c[11x4096],geom[7x4096],h[3x4096],alpha[3x4096],loads[3x4096],spring[3x4096])->(theta[4x4096],psi[1x4096],M_k[1x4096],Z[3x4096],status[1x4096]) */
static int casadi_f29(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=11;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f29(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_centre_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_centre_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_centre_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_centre_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_centre_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map4096_reactions_rows_centre_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_centre_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_centre_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_centre_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s28;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s12;
    case 4: return casadi_s12;
    case 5: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_centre_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    case 3: return casadi_s12;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 23;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 23*sizeof(casadi_real);
  return 0;
}

/* map128_reactions_rows_centre:(c[11x128],geom[7x128],h[3x128],alpha[3x128],loads[3x128],spring[3x128])->(theta[4x128],psi[1x128],M_k[1x128],Z[3x128],status[1x128]) */
static int casadi_f30(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=11;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f30(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_centre_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_centre_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_centre_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_centre_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_centre_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map128_reactions_rows_centre_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_centre_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_centre_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_centre_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s29;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s16;
    case 4: return casadi_s16;
    case 5: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_centre_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s16;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 23;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 23*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_centre_consts:(geom[7],loads[3],spring[3])->(c[11]) */
static int casadi_f31(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=-3.1415926535897931e+00;
  a06=(a04+a08);
  if (res[0]!=0) res[0][4]=a06;
  a08=(a04+a08);
  a06=sin(a02);
  a06=(a06*a01);
  a06=(-a06);
  a07=cos(a02);
  a07=(a01*a07);
  a00=(a00-a07);
  a06=atan2(a06,a00);
  a02=(a06-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a04=sin(a04);
  a00=casadi_sq(a04);
  a07=casadi_sq(a03);
  a00=(a00*a07);
  a02=(a02+a00);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a04=(a04*a03);
  a04=atan2(a04,a05);
  a01=(a01-a04);
  a08=(a08-a01);
  a08=(a08-a06);
  if (res[0]!=0) res[0][5]=a08;
  a06=arg[2]? arg[2][1] : 0;
  a01=0.;
  a04=(a06==a01);
  a04=(!a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[2]? arg[2][2] : 0;
  a04=(a01<a04);
  if (res[0]!=0) res[0][7]=a04;
  a04=(!a04);
  if (res[0]!=0) res[0][8]=a04;
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[1]? arg[1][2] : 0;
  a04=(a04*a05);
  if (res[0]!=0) res[0][9]=a04;
  a04=256.;
  a05=1.;
  a06=(a06==a01);
  a01=(a06?a05:0);
  a06=(!a06);
  a08=casadi_fabs(a08);
  a03=casadi_inf;
  a08=(a08<a03);
  a08=(a08?a05:0);
  a06=(a06?a08:0);
  a01=(a01+a06);
  a05=(a05-a01);
  a04=(a04*a05);
  if (res[0]!=0) res[0][10]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f31(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_centre_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s27;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_contact:(c[15],geom[7],h[3],alpha[3],loads[3],spring[3])->(theta[4],psi,M_k,Z[3],status) */
static int casadi_f32(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[2]? arg[2][1] : 0;
  a01=(a01-a02);
  a03=arg[1]? arg[1][4] : 0;
  a04=arg[3]? arg[3][0] : 0;
  a05=cos(a04);
  a06=arg[3]? arg[3][1] : 0;
  a07=cos(a06);
  a05=(a05-a07);
  a05=(a03*a05);
  a01=(a01+a05);
  a05=arg[0]? arg[0][0] : 0;
  a01=(a01/a05);
  a05=asin(a01);
  a00=(a00+a05);
  a05=(-a00);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[1]? arg[1][5] : 0;
  a08=(a00-a05);
  a09=(-a08);
  if (res[0]!=0) res[0][1]=a09;
  a09=arg[0]? arg[0][3] : 0;
  a10=arg[1]? arg[1][1] : 0;
  a08=sin(a08);
  a08=(a10*a08);
  a08=(a08-a02);
  a02=arg[2]? arg[2][2] : 0;
  a08=(a08+a02);
  a02=arg[3]? arg[3][2] : 0;
  a11=cos(a02);
  a07=(a07-a11);
  a07=(a03*a07);
  a08=(a08-a07);
  a07=arg[0]? arg[0][2] : 0;
  a08=(a08/a07);
  a07=asin(a08);
  a11=(a09-a07);
  a12=-3.1415926535897931e+00;
  a11=(a11+a12);
  a12=(-a11);
  if (res[0]!=0) res[0][2]=a12;
  a12=arg[1]? arg[1][6] : 0;
  a12=(a11+a12);
  a13=(-a12);
  if (res[0]!=0) res[0][3]=a13;
  a13=arg[0]? arg[0][4] : 0;
  a07=(a07-a09);
  a13=(a13-a07);
  a13=(a13-a00);
  if (res[1]!=0) res[1][0]=a13;
  a07=arg[0]? arg[0][7] : 0;
  a09=0.;
  a14=arg[5]? arg[5][0] : 0;
  a15=arg[0]? arg[0][6] : 0;
  a16=arg[0]? arg[0][5] : 0;
  a13=(a13-a16);
  a16=arg[5]? arg[5][1] : 0;
  a13=(a13*a16);
  a15=(a15?a13:0);
  a14=(a14+a15);
  a15=casadi_fmax(a09,a14);
  a07=(a07?a15:0);
  a15=arg[0]? arg[0][8] : 0;
  a15=(a15?a14:0);
  a07=(a07+a15);
  if (res[2]!=0) res[2][0]=a07;
  a12=cos(a12);
  a15=arg[1]? arg[1][3] : 0;
  a14=(a12*a15);
  a13=(a14*a07);
  a16=sin(a02);
  a17=(a03*a16);
  a18=(a17*a07);
  a19=(a13+a18);
  a20=arg[1]? arg[1][0] : 0;
  a21=cos(a00);
  a20=(a20*a21);
  a21=arg[1]? arg[1][2] : 0;
  a11=cos(a11);
  a21=(a21*a11);
  a11=arg[4]? arg[4][1] : 0;
  a22=(a21*a11);
  a23=(a20*a22);
  a24=(a14*a11);
  a05=(a05-a00);
  a05=cos(a05);
  a10=(a10*a05);
  a05=(a24*a10);
  a23=(a23+a05);
  a05=(a20*a24);
  a23=(a23-a05);
  a05=(a22*a10);
  a23=(a23-a05);
  a19=(a19+a23);
  a05=(a21*a07);
  a19=(a19-a05);
  a00=(a17*a20);
  a25=(a00*a11);
  a19=(a19-a25);
  a26=(a17*a10);
  a27=(a26*a11);
  a28=(2.*a27);
  a19=(a19+a28);
  a28=arg[4]? arg[4][0] : 0;
  a29=(a26*a28);
  a19=(a19+a29);
  a29=sin(a06);
  a30=(a03*a21);
  a31=(a29*a30);
  a32=(a31*a28);
  a19=(a19+a32);
  a32=arg[0]? arg[0][9] : 0;
  a33=(a32*a10);
  a19=(a19+a33);
  a33=arg[0]? arg[0][10] : 0;
  a34=(a29*a33);
  a35=(a34*a22);
  a19=(a19+a35);
  a35=(a10*a07);
  a19=(a19+a35);
  a35=(a03*a07);
  a36=(a29*a35);
  a19=(a19-a36);
  a36=arg[0]? arg[0][11] : 0;
  a37=(a29*a36);
  a19=(a19-a37);
  a37=(a21*a10);
  a38=(a37*a28);
  a19=(a19-a38);
  a38=arg[0]? arg[0][12] : 0;
  a16=(a16*a38);
  a38=(a29*a16);
  a39=arg[0]? arg[0][13] : 0;
  a40=(a38*a39);
  a19=(a19-a40);
  a40=(a38*a28);
  a19=(a19-a40);
  a34=(a24*a34);
  a19=(a19-a34);
  a26=(a26+a31);
  a31=sin(a04);
  a16=(a16*a31);
  a26=(a26+a16);
  a34=(a20*a21);
  a26=(a26+a34);
  a26=(a26-a00);
  a30=(a30*a31);
  a26=(a26-a30);
  a26=(a26-a37);
  a26=(a26-a38);
  a10=(a14*a10);
  a26=(a26+a10);
  a03=(a14*a03);
  a10=(a31*a03);
  a26=(a26+a10);
  a10=(a14*a20);
  a26=(a26-a10);
  a29=(a29*a03);
  a26=(a26-a29);
  a19=(a19/a26);
  if (res[3]!=0) res[3][0]=a19;
  a05=(a05+a27);
  a05=(a05+a23);
  a05=(a05-a13);
  a05=(a05-a18);
  a18=-2.;
  a18=(a18*a25);
  a05=(a05+a18);
  a39=(a16*a39);
  a05=(a05+a39);
  a16=(a16*a28);
  a05=(a05+a16);
  a35=(a35*a31);
  a05=(a05+a35);
  a36=(a36*a31);
  a05=(a05+a36);
  a31=(a31*a33);
  a24=(a24*a31);
  a05=(a05+a24);
  a34=(a34*a28);
  a05=(a05+a34);
  a00=(a00*a28);
  a05=(a05-a00);
  a30=(a30*a28);
  a05=(a05-a30);
  a30=(a20*a32);
  a05=(a05-a30);
  a20=(a20*a07);
  a05=(a05-a20);
  a31=(a22*a31);
  a05=(a05-a31);
  a05=(a05/a26);
  if (res[3]!=0) res[3][1]=a05;
  a28=(a12*a28);
  a28=(a28*a15);
  a32=(a32+a22);
  a32=(a32+a07);
  a28=(a28-a32);
  a12=(a12*a11);
  a12=(a12*a15);
  a28=(a28+a12);
  a14=(a14+a17);
  a14=(a14-a21);
  a28=(a28/a14);
  if (res[3]!=0) res[3][2]=a28;
  a01=casadi_fabs(a01);
  a14=1.;
  a01=(a01<=a14);
  a01=(!a01);
  a01=(a01?a14:0);
  a08=casadi_fabs(a08);
  a08=(a08<=a14);
  a08=(!a08);
  a14=2.;
  a08=(a08?a14:0);
  a01=(a01+a08);
  a04=casadi_fabs(a04);
  a08=1.5707963267948966e+00;
  a04=(a04<=a08);
  a06=casadi_fabs(a06);
  a06=(a06<=a08);
  a04=(a04&&a06);
  a02=casadi_fabs(a02);
  a02=(a02<=a08);
  a04=(a04&&a02);
  a04=(!a04);
  a02=4.;
  a04=(a04?a02:0);
  a01=(a01+a04);
  a04=8.;
  a19=(a19<a09);
  a04=(a04*a19);
  a19=16.;
  a05=(a05<a09);
  a19=(a19*a05);
  a04=(a04+a19);
  a19=32.;
  a28=(a28<a09);
  a19=(a19*a28);
  a04=(a04+a19);
  a01=(a01+a04);
  a04=arg[0]? arg[0][14] : 0;
  a01=(a01+a04);
  if (res[4]!=0) res[4][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f32(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s30;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_reactions_rows_contact:(c[15x4096],geom[7x4096],h[3x4096],alpha[3x4096],loads[3x4096],spring[3x4096])->(theta[4x4096],psi[1x4096],M_k[1x4096],Z[3x4096],status[1x4096]) */
static int casadi_f33(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=15;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f33(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_contact_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_contact_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map4096_reactions_rows_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_contact_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s31;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s12;
    case 4: return casadi_s12;
    case 5: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_contact_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    case 3: return casadi_s12;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 41;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 41*sizeof(casadi_real);
  return 0;
}

/* map128_reactions_rows_contact:(c[15x128],geom[7x128],h[3x128],alpha[3x128],loads[3x128],spring[3x128])->(theta[4x128],psi[1x128],M_k[1x128],Z[3x128],status[1x128]) */
static int casadi_f34(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=15;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f34(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_contact_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_contact_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map128_reactions_rows_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_contact_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s32;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s16;
    case 4: return casadi_s16;
    case 5: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_contact_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s16;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 41;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 41*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_contact_consts:(geom[7],loads[3],spring[3])->(c[15]) */
static int casadi_f35(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=-3.1415926535897931e+00;
  a06=(a04+a08);
  if (res[0]!=0) res[0][4]=a06;
  a08=(a04+a08);
  a06=sin(a02);
  a06=(a06*a01);
  a06=(-a06);
  a07=cos(a02);
  a07=(a01*a07);
  a00=(a00-a07);
  a06=atan2(a06,a00);
  a02=(a06-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a04=sin(a04);
  a00=casadi_sq(a04);
  a07=casadi_sq(a03);
  a00=(a00*a07);
  a02=(a02+a00);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a04=(a04*a03);
  a04=atan2(a04,a05);
  a01=(a01-a04);
  a08=(a08-a01);
  a08=(a08-a06);
  if (res[0]!=0) res[0][5]=a08;
  a06=arg[2]? arg[2][1] : 0;
  a01=0.;
  a04=(a06==a01);
  a04=(!a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[2]? arg[2][2] : 0;
  a04=(a01<a04);
  if (res[0]!=0) res[0][7]=a04;
  a04=(!a04);
  if (res[0]!=0) res[0][8]=a04;
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[1]? arg[1][2] : 0;
  a04=(a04*a05);
  if (res[0]!=0) res[0][9]=a04;
  a05=arg[0]? arg[0][4] : 0;
  a03=(2.*a05);
  if (res[0]!=0) res[0][10]=a03;
  a04=(a04*a05);
  if (res[0]!=0) res[0][11]=a04;
  a05=casadi_sq(a05);
  if (res[0]!=0) res[0][12]=a05;
  a05=3.;
  a04=arg[1]? arg[1][1] : 0;
  a05=(a05*a04);
  if (res[0]!=0) res[0][13]=a05;
  a05=256.;
  a04=1.;
  a06=(a06==a01);
  a01=(a06?a04:0);
  a06=(!a06);
  a08=casadi_fabs(a08);
  a03=casadi_inf;
  a08=(a08<a03);
  a08=(a08?a04:0);
  a06=(a06?a08:0);
  a01=(a01+a06);
  a04=(a04-a01);
  a05=(a05*a04);
  if (res[0]!=0) res[0][14]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f35(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_contact_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s30;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_bogie_forward:(c[49],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f36(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a01=(a00-a01);
  a04=(a01/a00);
  a05=arg[0]? arg[0][0] : 0;
  a06=(a04*a05);
  a07=arg[0]? arg[0][1] : 0;
  a06=(a06*a07);
  a08=arg[0]? arg[0][2] : 0;
  a06=(a06*a08);
  a09=arg[1]? arg[1][1] : 0;
  a06=(a06*a09);
  a10=arg[0]? arg[0][3] : 0;
  a11=(a04*a10);
  a12=arg[0]? arg[0][4] : 0;
  a13=(a04*a12);
  a14=arg[0]? arg[0][5] : 0;
  a14=(a13*a14);
  a11=(a11+a14);
  a06=(a06-a11);
  a06=(a03?a06:0);
  a11=(a04*a08);
  a14=arg[0]? arg[0][7] : 0;
  a15=1.;
  a16=(a02?a15:0);
  a17=casadi_sq(a01);
  a18=arg[0]? arg[0][6] : 0;
  a17=(a17/a18);
  a17=(a15-a17);
  a17=sqrt(a17);
  a17=(a03?a17:0);
  a16=(a16+a17);
  a17=(a16*a00);
  a18=(a14+a17);
  a19=(a04*a18);
  a19=(a03?a19:0);
  a20=arg[0]? arg[0][8] : 0;
  a21=(a03?a01:0);
  a21=(a20+a21);
  a22=(a16*a21);
  a19=(a19-a22);
  a19=(a11*a19);
  a19=(-a19);
  a19=(a03?a19:0);
  a22=(a16*a08);
  a21=(a04*a21);
  a21=(a03?a21:0);
  a23=(a16*a12);
  a21=(a21-a23);
  a18=(a16*a18);
  a21=(a21+a18);
  a21=(a22*a21);
  a19=(a19-a21);
  a21=casadi_sq(a04);
  a05=(a05*a21);
  a05=(a05*a08);
  a05=(a05*a09);
  a05=(a03?a05:0);
  a05=(a03?a05:0);
  a19=(a19+a05);
  a05=(a06/a19);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][9] : 0;
  a09=(a21*a14);
  a18=(a03?a09:0);
  a18=(a03?a18:0);
  a24=casadi_sq(a16);
  a25=(a24*a14);
  a18=(a18+a25);
  a26=(a16*a24);
  a26=(a00*a26);
  a18=(a18+a26);
  a27=(a21*a17);
  a28=(a03?a27:0);
  a28=(a03?a28:0);
  a18=(a18+a28);
  a28=(a05*a18);
  a29=arg[0]? arg[0][12] : 0;
  a30=arg[0]? arg[0][10] : 0;
  a31=(a21*a30);
  a32=(a03?a31:0);
  a32=(a03?a32:0);
  a33=(a24*a30);
  a32=(a32+a33);
  a34=arg[0]? arg[0][11] : 0;
  a35=(a21*a34);
  a36=(-a35);
  a36=(a03?a36:0);
  a36=(a03?a36:0);
  a32=(a32+a36);
  a36=(a24*a34);
  a32=(a32-a36);
  a29=(a29*a32);
  a28=(a28+a29);
  a29=(a31*a14);
  a37=(a35*a17);
  a29=(a29-a37);
  a29=(a03?a29:0);
  a29=(a03?a29:0);
  a37=(a33*a14);
  a29=(a29+a37);
  a37=(a26*a34);
  a29=(a29-a37);
  a37=(a35*a14);
  a37=(-a37);
  a37=(a03?a37:0);
  a37=(a03?a37:0);
  a29=(a29+a37);
  a37=(a36*a14);
  a29=(a29-a37);
  a17=(a31*a17);
  a17=(a03?a17:0);
  a17=(a03?a17:0);
  a29=(a29+a17);
  a17=(a26*a30);
  a29=(a29+a17);
  a29=(a07*a29);
  a28=(a28-a29);
  a29=(a28/a19);
  if (res[0]!=0) res[0][1]=a29;
  a27=(-a27);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a27=(a27-a26);
  a09=(-a09);
  a09=(a03?a09:0);
  a09=(a03?a09:0);
  a27=(a27+a09);
  a27=(a27-a25);
  a25=(a21*a12);
  a25=(a03?a25:0);
  a25=(a03?a25:0);
  a27=(a27+a25);
  a24=(a24*a12);
  a27=(a27+a24);
  a24=(a05*a27);
  a12=(a24/a19);
  if (res[0]!=0) res[0][2]=a12;
  a07=(a07*a23);
  a07=(a07*a08);
  a10=(a16*a10);
  a05=(a23*a05);
  a10=(a10+a05);
  a07=(a07-a10);
  a10=(a07/a19);
  if (res[0]!=0) res[0][3]=a10;
  a11=(a13-a11);
  a11=(-a11);
  a11=(a03?a11:0);
  a10=(a11/a19);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a18-a32);
  a05=(a10/a19);
  if (res[1]!=0) res[1][1]=a05;
  a05=(a27/a19);
  if (res[1]!=0) res[1][2]=a05;
  a22=(a22-a23);
  a05=(a22/a19);
  if (res[1]!=0) res[1][3]=a05;
  a05=0.;
  if (res[1]!=0) res[1][4]=a05;
  if (res[1]!=0) res[1][5]=a05;
  if (res[1]!=0) res[1][6]=a05;
  if (res[1]!=0) res[1][7]=a05;
  a08=arg[0]? arg[0][13] : 0;
  a12=(a04*a08);
  a12=(a03?a12:0);
  a25=(a04*a20);
  a09=(a25*a30);
  a09=(a03?a09:0);
  a26=(a16*a14);
  a29=(a26*a34);
  a09=(a09-a29);
  a29=(a31*a00);
  a29=(a03?a29:0);
  a29=(a03?a29:0);
  a09=(a09+a29);
  a29=(a33*a00);
  a09=(a09+a29);
  a29=(a23*a30);
  a09=(a09-a29);
  a26=(a26*a30);
  a09=(a09+a26);
  a26=(a35*a00);
  a26=(-a26);
  a26=(a03?a26:0);
  a26=(a03?a26:0);
  a09=(a09+a26);
  a26=(a36*a00);
  a09=(a09-a26);
  a25=(a25*a34);
  a25=(-a25);
  a25=(a03?a25:0);
  a09=(a09+a25);
  a25=(a23*a34);
  a09=(a09+a25);
  a12=(a12-a09);
  a25=(a12/a19);
  if (res[1]!=0) res[1][8]=a25;
  a31=(a20*a31);
  a31=(a03?a31:0);
  a31=(a03?a31:0);
  a25=(a20*a33);
  a31=(a31+a25);
  a33=(a33*a01);
  a33=(a03?a33:0);
  a31=(a31+a33);
  a21=(a04*a21);
  a21=(a00*a21);
  a33=(a21*a30);
  a33=(a03?a33:0);
  a33=(a03?a33:0);
  a33=(a03?a33:0);
  a31=(a31+a33);
  a35=(a35*a20);
  a35=(-a35);
  a35=(a03?a35:0);
  a35=(a03?a35:0);
  a31=(a31+a35);
  a35=(a36*a20);
  a31=(a31-a35);
  a36=(a36*a01);
  a36=(-a36);
  a36=(a03?a36:0);
  a31=(a31+a36);
  a21=(a34*a21);
  a21=(-a21);
  a21=(a03?a21:0);
  a21=(a03?a21:0);
  a21=(a03?a21:0);
  a31=(a31+a21);
  a21=arg[0]? arg[0][14] : 0;
  a32=(a32*a21);
  a32=(a31-a32);
  a21=(a32/a19);
  if (res[1]!=0) res[1][9]=a21;
  if (res[1]!=0) res[1][10]=a05;
  a21=(a13*a34);
  a14=(a04*a14);
  a36=(a14*a30);
  a21=(a21+a36);
  a21=(a03?a21:0);
  a20=(a16*a20);
  a36=(a20*a30);
  a21=(a21-a36);
  a30=(a13*a30);
  a30=(-a30);
  a30=(a03?a30:0);
  a21=(a21+a30);
  a14=(a34*a14);
  a14=(-a14);
  a14=(a03?a14:0);
  a21=(a21+a14);
  a34=(a34*a20);
  a21=(a21+a34);
  a16=(a16*a08);
  a16=(a21+a16);
  a08=(a16/a19);
  if (res[1]!=0) res[1][11]=a08;
  a08=arg[0]? arg[0][15] : 0;
  a13=(a13*a08);
  a13=(a03?a13:0);
  a13=(a13-a09);
  a09=(a13/a19);
  if (res[1]!=0) res[1][12]=a09;
  a18=(a18*a08);
  a31=(a31-a18);
  a18=(a31/a19);
  if (res[1]!=0) res[1][13]=a18;
  a18=(a27*a08);
  a09=(a18/a19);
  a09=(-a09);
  if (res[1]!=0) res[1][14]=a09;
  a23=(a23*a08);
  a21=(a21+a23);
  a23=(a21/a19);
  if (res[1]!=0) res[1][15]=a23;
  a23=arg[0]? arg[0][17] : 0;
  a08=arg[5]? arg[5][0] : 0;
  a09=arg[0]? arg[0][16] : 0;
  a08=(a08+a09);
  a09=casadi_fmax(a05,a08);
  a23=(a23?a09:0);
  a09=arg[0]? arg[0][18] : 0;
  a09=(a09?a08:0);
  a23=(a23+a09);
  if (res[2]!=0) res[2][0]=a23;
  a09=-1.5707963267948966e+00;
  a02=(a02?a09:0);
  a04=acos(a04);
  a04=(-a04);
  a03=(a03?a04:0);
  a02=(a02+a03);
  if (res[3]!=0) res[3][0]=a02;
  a03=arg[0]? arg[0][19] : 0;
  if (res[4]!=0) res[4][0]=a03;
  a03=arg[0]? arg[0][20] : 0;
  if (res[4]!=0) res[4][1]=a03;
  a03=arg[0]? arg[0][21] : 0;
  if (res[4]!=0) res[4][2]=a03;
  a03=arg[0]? arg[0][22] : 0;
  if (res[4]!=0) res[4][3]=a03;
  a03=arg[0]? arg[0][23] : 0;
  if (res[5]!=0) res[5][0]=a03;
  if (res[6]!=0) res[6][0]=a05;
  if (res[6]!=0) res[6][1]=a00;
  a03=arg[0]? arg[0][24] : 0;
  if (res[6]!=0) res[6][2]=a03;
  a03=arg[0]? arg[0][25] : 0;
  if (res[6]!=0) res[6][3]=a03;
  a03=arg[0]? arg[0][26] : 0;
  if (res[6]!=0) res[6][4]=a03;
  a03=arg[0]? arg[0][27] : 0;
  if (res[6]!=0) res[6][5]=a03;
  a03=arg[0]? arg[0][28] : 0;
  if (res[6]!=0) res[6][6]=a03;
  a03=arg[0]? arg[0][29] : 0;
  if (res[6]!=0) res[6][7]=a03;
  a03=arg[0]? arg[0][30] : 0;
  if (res[6]!=0) res[6][8]=a03;
  a03=arg[0]? arg[0][31] : 0;
  if (res[6]!=0) res[6][9]=a03;
  a03=arg[0]? arg[0][32] : 0;
  if (res[7]!=0) res[7][0]=a03;
  a03=arg[0]? arg[0][33] : 0;
  if (res[7]!=0) res[7][1]=a03;
  a03=sin(a02);
  a04=(-a03);
  if (res[8]!=0) res[8][0]=a04;
  a02=cos(a02);
  if (res[8]!=0) res[8][1]=a02;
  a09=(a02*a00);
  a08=arg[0]? arg[0][34] : 0;
  a09=(a09+a08);
  a08=(a03*a09);
  a34=arg[0]? arg[0][35] : 0;
  a00=(a03*a00);
  a34=(a34-a00);
  a00=(a02*a34);
  a08=(a08+a00);
  a08=(-a08);
  if (res[8]!=0) res[8][2]=a08;
  if (res[8]!=0) res[8][3]=a05;
  if (res[8]!=0) res[8][4]=a05;
  if (res[8]!=0) res[8][5]=a15;
  a08=arg[0]? arg[0][36] : 0;
  if (res[8]!=0) res[8][6]=a08;
  if (res[8]!=0) res[8][7]=a05;
  if (res[8]!=0) res[8][8]=a05;
  if (res[8]!=0) res[8][9]=a15;
  if (res[8]!=0) res[8][10]=a05;
  a08=arg[0]? arg[0][37] : 0;
  if (res[8]!=0) res[8][11]=a08;
  a08=(-a02);
  if (res[8]!=0) res[8][12]=a08;
  if (res[8]!=0) res[8][13]=a04;
  a03=(a03*a34);
  a02=(a02*a09);
  a03=(a03-a02);
  if (res[8]!=0) res[8][14]=a03;
  if (res[8]!=0) res[8][15]=a05;
  a03=-1.;
  if (res[8]!=0) res[8][16]=a03;
  if (res[8]!=0) res[8][17]=a05;
  a02=arg[0]? arg[0][38] : 0;
  if (res[8]!=0) res[8][18]=a02;
  if (res[8]!=0) res[8][19]=a05;
  if (res[8]!=0) res[8][20]=a03;
  if (res[8]!=0) res[8][21]=a05;
  if (res[8]!=0) res[8][22]=a05;
  a03=arg[0]? arg[0][39] : 0;
  if (res[8]!=0) res[8][23]=a03;
  if (res[9]!=0) res[9][0]=a05;
  a03=arg[0]? arg[0][40] : 0;
  if (res[9]!=0) res[9][1]=a03;
  a03=arg[0]? arg[0][41] : 0;
  a03=(a23-a03);
  a02=arg[0]? arg[0][42] : 0;
  a03=(a03-a02);
  if (res[9]!=0) res[9][2]=a03;
  a03=arg[0]? arg[0][45] : 0;
  a02=arg[0]? arg[0][43] : 0;
  a23=(a23+a02);
  a02=arg[0]? arg[0][44] : 0;
  a23=(a23+a02);
  a03=(a03-a23);
  if (res[9]!=0) res[9][3]=a03;
  if (res[10]!=0) res[10][0]=a05;
  a03=arg[0]? arg[0][46] : 0;
  if (res[10]!=0) res[10][1]=a03;
  if (res[11]!=0) res[11][0]=a15;
  if (res[11]!=0) res[11][1]=a15;
  a03=arg[0]? arg[0][47] : 0;
  a23=128.;
  a05=(a19!=a05);
  a19=casadi_fabs(a19);
  a02=casadi_inf;
  a19=(a19<a02);
  a21=casadi_fabs(a21);
  a21=(a21<a02);
  a18=casadi_fabs(a18);
  a18=(a18<a02);
  a31=casadi_fabs(a31);
  a31=(a31<a02);
  a13=casadi_fabs(a13);
  a13=(a13<a02);
  a16=casadi_fabs(a16);
  a16=(a16<a02);
  a32=casadi_fabs(a32);
  a32=(a32<a02);
  a12=casadi_fabs(a12);
  a12=(a12<a02);
  a22=casadi_fabs(a22);
  a22=(a22<a02);
  a27=casadi_fabs(a27);
  a27=(a27<a02);
  a10=casadi_fabs(a10);
  a10=(a10<a02);
  a11=casadi_fabs(a11);
  a11=(a11<a02);
  a07=casadi_fabs(a07);
  a07=(a07<a02);
  a24=casadi_fabs(a24);
  a24=(a24<a02);
  a28=casadi_fabs(a28);
  a28=(a28<a02);
  a06=casadi_fabs(a06);
  a06=(a06<a02);
  a06=(a06?a15:0);
  a28=(a28?a06:0);
  a24=(a24?a28:0);
  a07=(a07?a24:0);
  a11=(a11?a07:0);
  a10=(a10?a11:0);
  a27=(a27?a10:0);
  a22=(a22?a27:0);
  a12=(a12?a22:0);
  a32=(a32?a12:0);
  a16=(a16?a32:0);
  a13=(a13?a16:0);
  a31=(a31?a13:0);
  a18=(a18?a31:0);
  a21=(a21?a18:0);
  a19=(a19?a21:0);
  a05=(a05?a19:0);
  a15=(a15-a05);
  a23=(a23*a15);
  a03=(a03+a23);
  a23=arg[0]? arg[0][48] : 0;
  a03=(a03+a23);
  if (res[12]!=0) res[12][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f36(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_A_bogie_forward:(c[49x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f37(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=49;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f37(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s34;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_A_bogie_forward:(c[49x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f38(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=49;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f38(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s39;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_bogie_forward_consts:(geom[7],loads[3],spring[2])->(c[49]) */
static int casadi_f39(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a01=(a01*a02);
  a01=(-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a00);
  a04=(a02*a04);
  a04=(a03-a04);
  a01=atan2(a01,a04);
  a04=(a00-a01);
  a05=cos(a04);
  if (res[0]!=0) res[0][0]=a05;
  a06=arg[1]? arg[1][0] : 0;
  a07=3.;
  a08=arg[1]? arg[1][1] : 0;
  a09=(a07*a08);
  a09=(a06+a09);
  if (res[0]!=0) res[0][1]=a09;
  a09=arg[0]? arg[0][2] : 0;
  a10=arg[0]? arg[0][6] : 0;
  a11=sin(a10);
  a12=arg[0]? arg[0][3] : 0;
  a13=(a11*a12);
  a14=cos(a10);
  a14=(a12*a14);
  a14=(a09-a14);
  a13=atan2(a13,a14);
  a15=(a01-a00);
  a16=sin(a15);
  a16=(a02*a16);
  a14=casadi_sq(a14);
  a11=casadi_sq(a11);
  a17=casadi_sq(a12);
  a11=(a11*a17);
  a14=(a14+a11);
  a14=sqrt(a14);
  a14=(a16/a14);
  a11=asin(a14);
  a17=(a13-a11);
  a18=-3.1415926535897931e+00;
  a17=(a17+a18);
  a19=cos(a17);
  a19=(a09*a19);
  a20=(a17+a10);
  a21=cos(a20);
  a21=(a12*a21);
  a22=(a19-a21);
  if (res[0]!=0) res[0][2]=a22;
  a23=cos(a01);
  a23=(a03*a23);
  a24=(a23*a08);
  a05=(a05*a02);
  a25=(a05*a08);
  a24=(a24+a25);
  a25=(a22*a24);
  if (res[0]!=0) res[0][3]=a25;
  if (res[0]!=0) res[0][4]=a05;
  a05=arg[1]? arg[1][2] : 0;
  a25=(a06*a05);
  a26=(a21*a06);
  a25=(a25-a26);
  a26=(a22*a08);
  a26=(a25+a26);
  if (res[0]!=0) res[0][5]=a26;
  a26=arg[0]? arg[0][4] : 0;
  a27=casadi_sq(a26);
  if (res[0]!=0) res[0][6]=a27;
  if (res[0]!=0) res[0][7]=a23;
  a23=(-a01);
  a27=sin(a23);
  a27=(a03*a27);
  if (res[0]!=0) res[0][8]=a27;
  a27=(a22*a08);
  a25=(a25+a27);
  if (res[0]!=0) res[0][9]=a25;
  if (res[0]!=0) res[0][10]=a19;
  if (res[0]!=0) res[0][11]=a21;
  if (res[0]!=0) res[0][12]=a24;
  a04=sin(a04);
  a04=(a02*a04);
  a04=(a26+a04);
  a22=(a22*a04);
  if (res[0]!=0) res[0][13]=a22;
  if (res[0]!=0) res[0][14]=a04;
  a04=(-a17);
  a04=sin(a04);
  a04=(a09*a04);
  a04=(a26+a04);
  a22=(-a20);
  a24=sin(a22);
  a24=(a12*a24);
  a04=(a04-a24);
  if (res[0]!=0) res[0][15]=a04;
  a04=arg[2]? arg[2][0] : 0;
  a24=0.;
  a21=(a04==a24);
  a21=(!a21);
  a19=(a10+a18);
  a25=asin(a14);
  a27=(a25-a13);
  a19=(a19-a27);
  a19=(a19-a01);
  a18=(a10+a18);
  a28=sin(a00);
  a28=(a28*a02);
  a28=(-a28);
  a29=cos(a00);
  a29=(a02*a29);
  a29=(a03-a29);
  a28=atan2(a28,a29);
  a29=(a28-a00);
  a29=sin(a29);
  a29=(a02*a29);
  a30=cos(a10);
  a30=(a12*a30);
  a30=(a09-a30);
  a31=casadi_sq(a30);
  a32=sin(a10);
  a33=casadi_sq(a32);
  a34=casadi_sq(a12);
  a33=(a33*a34);
  a31=(a31+a33);
  a31=sqrt(a31);
  a29=(a29/a31);
  a29=asin(a29);
  a32=(a32*a12);
  a32=atan2(a32,a30);
  a29=(a29-a32);
  a18=(a18-a29);
  a18=(a18-a28);
  a28=(a19-a18);
  a28=(a28*a04);
  a21=(a21?a28:0);
  if (res[0]!=0) res[0][16]=a21;
  a21=arg[2]? arg[2][1] : 0;
  a21=(a24<a21);
  if (res[0]!=0) res[0][17]=a21;
  a21=(!a21);
  if (res[0]!=0) res[0][18]=a21;
  if (res[0]!=0) res[0][19]=a23;
  a21=(-a15);
  if (res[0]!=0) res[0][20]=a21;
  a21=(-a17);
  if (res[0]!=0) res[0][21]=a21;
  if (res[0]!=0) res[0][22]=a22;
  if (res[0]!=0) res[0][23]=a19;
  a19=cos(a01);
  a19=(a03*a19);
  a15=cos(a15);
  a15=(a02*a15);
  a15=(a19-a15);
  if (res[0]!=0) res[0][24]=a15;
  a15=sin(a01);
  a15=(a03*a15);
  a15=(a26-a15);
  a16=(a16+a15);
  if (res[0]!=0) res[0][25]=a16;
  a13=(a13+a10);
  a25=(a13-a25);
  a10=cos(a25);
  a10=(a12*a10);
  a10=(a19-a10);
  a16=cos(a27);
  a16=(a09*a16);
  a16=(a10+a16);
  if (res[0]!=0) res[0][26]=a16;
  a25=sin(a25);
  a25=(a12*a25);
  a25=(a15+a25);
  a27=sin(a27);
  a27=(a09*a27);
  a27=(a25+a27);
  if (res[0]!=0) res[0][27]=a27;
  if (res[0]!=0) res[0][28]=a10;
  if (res[0]!=0) res[0][29]=a25;
  if (res[0]!=0) res[0][30]=a19;
  if (res[0]!=0) res[0][31]=a15;
  a15=3.1415926535897931e+00;
  a15=(a15-a01);
  if (res[0]!=0) res[0][32]=a15;
  a11=(a11+a13);
  a11=(-a11);
  if (res[0]!=0) res[0][33]=a11;
  a23=sin(a23);
  a23=(a03*a23);
  if (res[0]!=0) res[0][34]=a23;
  a23=cos(a01);
  a03=(a03*a23);
  if (res[0]!=0) res[0][35]=a03;
  a00=(a00-a01);
  a01=cos(a00);
  a01=(a02*a01);
  a23=(-a01);
  if (res[0]!=0) res[0][36]=a23;
  a20=cos(a20);
  a23=(a20*a12);
  a11=cos(a17);
  a11=(a09*a11);
  a13=(a23-a11);
  if (res[0]!=0) res[0][37]=a13;
  a00=sin(a00);
  a02=(a02*a00);
  a02=(a26+a02);
  a02=(-a02);
  if (res[0]!=0) res[0][38]=a02;
  a17=(-a17);
  a17=sin(a17);
  a09=(a09*a17);
  a26=(a26+a09);
  a22=sin(a22);
  a22=(a12*a22);
  a26=(a26-a22);
  a26=(-a26);
  if (res[0]!=0) res[0][39]=a26;
  a07=(a07*a08);
  a07=(a06+a07);
  if (res[0]!=0) res[0][40]=a07;
  a01=(a01*a08);
  if (res[0]!=0) res[0][41]=a01;
  a03=(a03*a08);
  if (res[0]!=0) res[0][42]=a03;
  a05=(a06*a05);
  if (res[0]!=0) res[0][43]=a05;
  a11=(a11-a23);
  a08=(a08*a11);
  if (res[0]!=0) res[0][44]=a08;
  a20=(a20*a06);
  a20=(a20*a12);
  if (res[0]!=0) res[0][45]=a20;
  a20=(-a14);
  if (res[0]!=0) res[0][46]=a20;
  a14=casadi_fabs(a14);
  a20=1.;
  a14=(a14<=a20);
  a14=(!a14);
  a12=2.;
  a14=(a14?a12:0);
  if (res[0]!=0) res[0][47]=a14;
  a14=256.;
  a04=(a04==a24);
  a24=(a04?a20:0);
  a04=(!a04);
  a18=casadi_fabs(a18);
  a12=casadi_inf;
  a18=(a18<a12);
  a18=(a18?a20:0);
  a04=(a04?a18:0);
  a24=(a24+a04);
  a20=(a20-a24);
  a14=(a14*a20);
  if (res[0]!=0) res[0][48]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f39(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_bogie_forward:(c[21],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f40(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[1]? arg[1][4] : 0;
  a02=arg[5]? arg[5][0] : 0;
  a03=(a01<=a02);
  a04=1.;
  a05=(a03?a04:0);
  a03=(!a03);
  a02=(a01-a02);
  a06=casadi_sq(a02);
  a07=arg[0]? arg[0][0] : 0;
  a06=(a06/a07);
  a06=(a04-a06);
  a06=sqrt(a06);
  a06=(a03?a06:0);
  a05=(a05+a06);
  a06=arg[0]? arg[0][1] : 0;
  a07=(a05*a06);
  a08=(a00*a07);
  a09=arg[0]? arg[0][3] : 0;
  a08=(a08*a09);
  a10=arg[0]? arg[0][4] : 0;
  a11=(a05*a10);
  a12=arg[0]? arg[0][5] : 0;
  a13=(a07*a12);
  a11=(a11+a13);
  a08=(a08-a11);
  a11=(a05*a09);
  a13=(a11-a07);
  a14=arg[0]? arg[0][7] : 0;
  a15=0.;
  a16=arg[6]? arg[6][0] : 0;
  a17=arg[0]? arg[0][6] : 0;
  a16=(a16+a17);
  a17=casadi_fmax(a15,a16);
  a14=(a14?a17:0);
  a17=arg[0]? arg[0][8] : 0;
  a17=(a17?a16:0);
  a14=(a14+a17);
  a17=(a13*a14);
  a16=(a02/a01);
  a18=(a16*a06);
  a19=arg[0]? arg[0][9] : 0;
  a20=(a18*a19);
  a21=arg[0]? arg[0][10] : 0;
  a22=(a16*a21);
  a23=arg[0]? arg[0][11] : 0;
  a24=(a22*a23);
  a20=(a20+a24);
  a20=(a03?a20:0);
  a24=arg[0]? arg[0][12] : 0;
  a25=(a05*a24);
  a26=(a25*a23);
  a20=(a20-a26);
  a26=(a18*a23);
  a26=(-a26);
  a26=(a03?a26:0);
  a20=(a20+a26);
  a22=(a19*a22);
  a22=(-a22);
  a22=(a03?a22:0);
  a20=(a20+a22);
  a25=(a19*a25);
  a20=(a20+a25);
  a25=arg[0]? arg[0][13] : 0;
  a22=(a05*a25);
  a22=(a20+a22);
  a26=arg[7]? arg[7][1] : 0;
  a27=(a22*a26);
  a17=(a17+a27);
  a27=arg[0]? arg[0][14] : 0;
  a28=(a07*a27);
  a20=(a20+a28);
  a28=arg[7]? arg[7][2] : 0;
  a29=(a20*a28);
  a17=(a17+a29);
  a17=(a08+a17);
  a29=(a16*a09);
  a30=(a05*a01);
  a31=(a21+a30);
  a32=(a16*a31);
  a32=(a03?a32:0);
  a33=(a03?a02:0);
  a33=(a24+a33);
  a34=(a05*a33);
  a32=(a32-a34);
  a32=(a29*a32);
  a32=(-a32);
  a32=(a03?a32:0);
  a33=(a16*a33);
  a33=(a03?a33:0);
  a33=(a33-a07);
  a31=(a05*a31);
  a33=(a33+a31);
  a11=(a11*a33);
  a32=(a32-a11);
  a11=arg[0]? arg[0][15] : 0;
  a33=casadi_sq(a16);
  a31=(a11*a33);
  a31=(a31*a09);
  a34=arg[1]? arg[1][1] : 0;
  a31=(a31*a34);
  a31=(a03?a31:0);
  a31=(a03?a31:0);
  a32=(a32+a31);
  a17=(a17/a32);
  a31=arg[0]? arg[0][19] : 0;
  a35=128.;
  a36=(a32!=a15);
  a37=casadi_fabs(a32);
  a38=casadi_inf;
  a37=(a37<a38);
  a20=casadi_fabs(a20);
  a20=(a20<a38);
  a39=(a33*a30);
  a40=(-a39);
  a40=(a03?a40:0);
  a40=(a03?a40:0);
  a41=casadi_sq(a05);
  a42=(a05*a41);
  a42=(a01*a42);
  a40=(a40-a42);
  a43=(a33*a21);
  a44=(-a43);
  a44=(a03?a44:0);
  a44=(a03?a44:0);
  a40=(a40+a44);
  a44=(a41*a21);
  a40=(a40-a44);
  a45=(a33*a06);
  a45=(a03?a45:0);
  a45=(a03?a45:0);
  a40=(a40+a45);
  a06=(a41*a06);
  a40=(a40+a06);
  a06=(a40*a27);
  a45=casadi_fabs(a06);
  a45=(a45<a38);
  a46=(a33*a23);
  a47=(a24*a46);
  a47=(a03?a47:0);
  a47=(a03?a47:0);
  a48=(a41*a23);
  a49=(a24*a48);
  a47=(a47+a49);
  a49=(a48*a02);
  a49=(a03?a49:0);
  a47=(a47+a49);
  a49=(a16*a33);
  a49=(a01*a49);
  a50=(a49*a23);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a47=(a47+a50);
  a33=(a33*a19);
  a50=(a33*a24);
  a50=(-a50);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a47=(a47+a50);
  a41=(a41*a19);
  a50=(a41*a24);
  a47=(a47-a50);
  a02=(a41*a02);
  a02=(-a02);
  a02=(a03?a02:0);
  a47=(a47+a02);
  a49=(a19*a49);
  a49=(-a49);
  a49=(a03?a49:0);
  a49=(a03?a49:0);
  a49=(a03?a49:0);
  a47=(a47+a49);
  a43=(a03?a43:0);
  a43=(a03?a43:0);
  a43=(a43+a44);
  a43=(a43+a42);
  a39=(a03?a39:0);
  a39=(a03?a39:0);
  a43=(a43+a39);
  a39=(a43*a27);
  a39=(a47-a39);
  a44=casadi_fabs(a39);
  a44=(a44<a38);
  a27=(a18*a27);
  a27=(a03?a27:0);
  a24=(a16*a24);
  a49=(a24*a23);
  a49=(a03?a49:0);
  a02=(a05*a21);
  a50=(a02*a19);
  a49=(a49-a50);
  a50=(a46*a01);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a49=(a49+a50);
  a50=(a48*a01);
  a49=(a49+a50);
  a50=(a07*a23);
  a49=(a49-a50);
  a02=(a02*a23);
  a49=(a49+a02);
  a02=(a33*a01);
  a02=(-a02);
  a02=(a03?a02:0);
  a02=(a03?a02:0);
  a49=(a49+a02);
  a01=(a41*a01);
  a49=(a49-a01);
  a24=(a24*a19);
  a24=(-a24);
  a24=(a03?a24:0);
  a49=(a49+a24);
  a07=(a07*a19);
  a49=(a49+a07);
  a27=(a27-a49);
  a07=casadi_fabs(a27);
  a07=(a07<a38);
  a22=casadi_fabs(a22);
  a22=(a22<a38);
  a24=(a03?a46:0);
  a24=(a03?a24:0);
  a24=(a24+a48);
  a01=(-a33);
  a01=(a03?a01:0);
  a01=(a03?a01:0);
  a24=(a24+a01);
  a24=(a24-a41);
  a01=arg[0]? arg[0][16] : 0;
  a01=(a24*a01);
  a47=(a47-a01);
  a01=casadi_fabs(a47);
  a01=(a01<a38);
  a25=(a16*a25);
  a25=(a03?a25:0);
  a25=(a25-a49);
  a49=casadi_fabs(a25);
  a49=(a49<a38);
  a13=casadi_fabs(a13);
  a13=(a13<a38);
  a02=casadi_fabs(a40);
  a02=(a02<a38);
  a50=(a43-a24);
  a51=casadi_fabs(a50);
  a51=(a51<a38);
  a29=(a18-a29);
  a52=(-a29);
  a52=(a03?a52:0);
  a52=casadi_fabs(a52);
  a52=(a52<a38);
  a08=casadi_fabs(a08);
  a08=(a08<a38);
  a53=(a12*a40);
  a54=casadi_fabs(a53);
  a54=(a54<a38);
  a12=(a12*a43);
  a43=arg[0]? arg[0][17] : 0;
  a43=(a43*a24);
  a12=(a12+a43);
  a43=(a46*a21);
  a24=(a33*a30);
  a43=(a43-a24);
  a43=(a03?a43:0);
  a43=(a03?a43:0);
  a48=(a48*a21);
  a43=(a43+a48);
  a19=(a42*a19);
  a43=(a43-a19);
  a33=(a33*a21);
  a33=(-a33);
  a33=(a03?a33:0);
  a33=(a03?a33:0);
  a43=(a43+a33);
  a41=(a41*a21);
  a43=(a43-a41);
  a46=(a46*a30);
  a46=(a03?a46:0);
  a46=(a03?a46:0);
  a43=(a43+a46);
  a42=(a42*a23);
  a43=(a43+a42);
  a43=(a00*a43);
  a12=(a12-a43);
  a43=casadi_fabs(a12);
  a43=(a43<a38);
  a11=(a16*a11);
  a11=(a11*a00);
  a11=(a11*a09);
  a11=(a11*a34);
  a10=(a16*a10);
  a34=arg[0]? arg[0][18] : 0;
  a18=(a18*a34);
  a10=(a10+a18);
  a11=(a11-a10);
  a11=(a03?a11:0);
  a10=casadi_fabs(a11);
  a10=(a10<a38);
  a10=(a10?a04:0);
  a43=(a43?a10:0);
  a54=(a54?a43:0);
  a08=(a08?a54:0);
  a52=(a52?a08:0);
  a51=(a51?a52:0);
  a02=(a02?a51:0);
  a13=(a13?a02:0);
  a49=(a49?a13:0);
  a01=(a01?a49:0);
  a22=(a22?a01:0);
  a07=(a07?a22:0);
  a44=(a44?a07:0);
  a45=(a45?a44:0);
  a20=(a20?a45:0);
  a37=(a37?a20:0);
  a36=(a36?a37:0);
  a04=(a04-a36);
  a35=(a35*a04);
  a31=(a31+a35);
  a35=arg[0]? arg[0][20] : 0;
  a31=(a31+a35);
  a35=(a31==a15);
  a35=(!a35);
  a04=casadi_nan;
  a35=(a35?a04:0);
  a17=(a17+a35);
  if (res[0]!=0) res[0][0]=a17;
  a04=(a26+a35);
  if (res[0]!=0) res[0][1]=a04;
  a36=(a28+a35);
  if (res[0]!=0) res[0][2]=a36;
  a29=(a29*a14);
  a29=(-a29);
  a29=(a03?a29:0);
  a25=(a25*a26);
  a29=(a29+a25);
  a27=(a27*a28);
  a29=(a29+a27);
  a11=(a11+a29);
  a11=(a11/a32);
  a11=(a11+a35);
  a29=(a16*a11);
  a29=(a03?a29:0);
  a27=(a05*a17);
  a29=(a29+a27);
  if (res[1]!=0) res[1][0]=a29;
  a50=(a50*a14);
  a47=(a47*a26);
  a50=(a50+a47);
  a39=(a39*a28);
  a50=(a50+a39);
  a12=(a12+a50);
  a12=(a12/a32);
  a12=(a12+a35);
  if (res[1]!=0) res[1][1]=a12;
  a40=(a40*a14);
  a06=(a06*a28);
  a40=(a40-a06);
  a53=(a53+a40);
  a53=(a53/a32);
  a53=(a53+a35);
  if (res[1]!=0) res[1][2]=a53;
  a05=(a11*a05);
  a16=(a16*a17);
  a16=(-a16);
  a03=(a03?a16:0);
  a05=(a05+a03);
  if (res[2]!=0) res[2][0]=a05;
  if (res[3]!=0) res[3][0]=a14;
  a14=arg[8]? arg[8][0] : 0;
  a05=(a11*a14);
  a17=casadi_fabs(a17);
  a05=(a05-a17);
  if (res[4]!=0) res[4][0]=a05;
  if (res[4]!=0) res[4][1]=a11;
  a17=(a12<=a15);
  a17=(!a17);
  a03=arg[4]? arg[4][0] : 0;
  a16=(a12*a14);
  a16=(a03+a16);
  a17=(a17?a16:0);
  a04=casadi_fabs(a04);
  a17=(a17-a04);
  if (res[4]!=0) res[4][2]=a17;
  if (res[4]!=0) res[4][3]=a12;
  a15=(a53<=a15);
  a15=(!a15);
  a14=(a53*a14);
  a03=(a03+a14);
  a15=(a15?a03:0);
  a36=casadi_fabs(a36);
  a15=(a15-a36);
  if (res[4]!=0) res[4][4]=a15;
  if (res[4]!=0) res[4][5]=a53;
  a05=casadi_fmin(a05,a11);
  a05=casadi_fmin(a05,a17);
  a05=casadi_fmin(a05,a12);
  a05=casadi_fmin(a05,a15);
  a05=casadi_fmin(a05,a53);
  a05=(a05+a35);
  if (res[5]!=0) res[5][0]=a05;
  if (res[6]!=0) res[6][0]=a31;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f40(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s44;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_A_bogie_forward:(c[21x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f41(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f40(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=21;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f41(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s45;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 55;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 55*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_A_bogie_forward:(c[21x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f42(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f40(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=21;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f42(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s46;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 55;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 55*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[21]) */
static int casadi_f43(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][1] : 0;
  a02=(a02*a03);
  a02=(-a02);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a04-a05);
  a02=atan2(a02,a05);
  a05=(a01-a02);
  a06=cos(a05);
  a07=(a06*a03);
  if (res[0]!=0) res[0][1]=a07;
  a08=arg[1]? arg[1][0] : 0;
  a09=3.;
  a10=arg[1]? arg[1][1] : 0;
  a09=(a09*a10);
  a09=(a08+a09);
  if (res[0]!=0) res[0][2]=a09;
  a09=arg[0]? arg[0][2] : 0;
  a11=arg[0]? arg[0][6] : 0;
  a12=sin(a11);
  a13=arg[0]? arg[0][3] : 0;
  a14=(a12*a13);
  a15=cos(a11);
  a15=(a13*a15);
  a15=(a09-a15);
  a14=atan2(a14,a15);
  a16=(a02-a01);
  a16=sin(a16);
  a16=(a03*a16);
  a15=casadi_sq(a15);
  a12=casadi_sq(a12);
  a17=casadi_sq(a13);
  a12=(a12*a17);
  a15=(a15+a12);
  a15=sqrt(a15);
  a16=(a16/a15);
  a15=asin(a16);
  a15=(a14-a15);
  a12=-3.1415926535897931e+00;
  a15=(a15+a12);
  a17=cos(a15);
  a17=(a09*a17);
  a18=(a15+a11);
  a19=cos(a18);
  a19=(a13*a19);
  a20=(a17-a19);
  if (res[0]!=0) res[0][3]=a20;
  a21=cos(a02);
  a21=(a04*a21);
  a22=(a21*a10);
  a07=(a07*a10);
  a22=(a22+a07);
  a07=(a20*a22);
  if (res[0]!=0) res[0][4]=a07;
  a07=arg[1]? arg[1][2] : 0;
  a07=(a08*a07);
  a08=(a19*a08);
  a07=(a07-a08);
  a08=(a20*a10);
  a08=(a07+a08);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[2]? arg[2][0] : 0;
  a23=0.;
  a24=(a08==a23);
  a24=(!a24);
  a25=(a11+a12);
  a26=asin(a16);
  a26=(a26-a14);
  a25=(a25-a26);
  a25=(a25-a02);
  a12=(a11+a12);
  a26=sin(a01);
  a26=(a26*a03);
  a26=(-a26);
  a14=cos(a01);
  a14=(a03*a14);
  a14=(a04-a14);
  a26=atan2(a26,a14);
  a01=(a26-a01);
  a01=sin(a01);
  a01=(a03*a01);
  a14=cos(a11);
  a14=(a13*a14);
  a14=(a09-a14);
  a27=casadi_sq(a14);
  a11=sin(a11);
  a28=casadi_sq(a11);
  a29=casadi_sq(a13);
  a28=(a28*a29);
  a27=(a27+a28);
  a27=sqrt(a27);
  a01=(a01/a27);
  a01=asin(a01);
  a11=(a11*a13);
  a11=atan2(a11,a14);
  a01=(a01-a11);
  a12=(a12-a01);
  a12=(a12-a26);
  a25=(a25-a12);
  a25=(a25*a08);
  a24=(a24?a25:0);
  if (res[0]!=0) res[0][6]=a24;
  a24=arg[2]? arg[2][1] : 0;
  a24=(a23<a24);
  if (res[0]!=0) res[0][7]=a24;
  a24=(!a24);
  if (res[0]!=0) res[0][8]=a24;
  if (res[0]!=0) res[0][9]=a19;
  if (res[0]!=0) res[0][10]=a21;
  if (res[0]!=0) res[0][11]=a17;
  a02=(-a02);
  a02=sin(a02);
  a04=(a04*a02);
  if (res[0]!=0) res[0][12]=a04;
  a05=sin(a05);
  a03=(a03*a05);
  a03=(a00+a03);
  a05=(a20*a03);
  if (res[0]!=0) res[0][13]=a05;
  a15=(-a15);
  a15=sin(a15);
  a09=(a09*a15);
  a00=(a00+a09);
  a18=(-a18);
  a18=sin(a18);
  a13=(a13*a18);
  a00=(a00-a13);
  if (res[0]!=0) res[0][14]=a00;
  if (res[0]!=0) res[0][15]=a06;
  if (res[0]!=0) res[0][16]=a03;
  if (res[0]!=0) res[0][17]=a22;
  a20=(a20*a10);
  a07=(a07+a20);
  if (res[0]!=0) res[0][18]=a07;
  a16=casadi_fabs(a16);
  a07=1.;
  a16=(a16<=a07);
  a16=(!a16);
  a20=2.;
  a16=(a16?a20:0);
  if (res[0]!=0) res[0][19]=a16;
  a16=256.;
  a08=(a08==a23);
  a23=(a08?a07:0);
  a08=(!a08);
  a12=casadi_fabs(a12);
  a20=casadi_inf;
  a12=(a12<a20);
  a12=(a12?a07:0);
  a08=(a08?a12:0);
  a23=(a23+a08);
  a07=(a07-a23);
  a16=(a16*a07);
  if (res[0]!=0) res[0][20]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f43(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s44;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_bogie_forward:(c[16],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f44(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[1]? arg[1][4] : 0;
  a02=arg[4]? arg[4][0] : 0;
  a03=(a01<=a02);
  a04=(!a03);
  a05=arg[1]? arg[1][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[1]? arg[1][1] : 0;
  a08=arg[0]? arg[0][1] : 0;
  a09=arg[0]? arg[0][0] : 0;
  a09=(a02/a09);
  a10=asin(a09);
  a11=(a08+a10);
  a12=arg[1]? arg[1][5] : 0;
  a13=(a11-a12);
  a14=sin(a13);
  a14=(a07*a14);
  a15=arg[0]? arg[0][2] : 0;
  a15=(a14/a15);
  a16=asin(a15);
  a17=(a06-a16);
  a18=-3.1415926535897931e+00;
  a17=(a17+a18);
  a18=cos(a17);
  a18=(a05*a18);
  a19=(a01-a02);
  a20=(a19/a01);
  a21=casadi_sq(a20);
  a22=(a18*a21);
  a12=(a12-a11);
  a23=cos(a12);
  a23=(a07*a23);
  a24=(a22*a23);
  a24=(a04?a24:0);
  a24=(a04?a24:0);
  a25=1.;
  a26=(a03?a25:0);
  a27=casadi_sq(a19);
  a28=arg[0]? arg[0][4] : 0;
  a27=(a27/a28);
  a27=(a25-a27);
  a27=sqrt(a27);
  a27=(a04?a27:0);
  a26=(a26+a27);
  a27=casadi_sq(a26);
  a28=(a18*a27);
  a29=(a28*a23);
  a24=(a24+a29);
  a29=(a26*a27);
  a29=(a01*a29);
  a30=arg[1]? arg[1][6] : 0;
  a30=(a17+a30);
  a31=cos(a30);
  a32=arg[1]? arg[1][3] : 0;
  a33=(a31*a32);
  a34=(a29*a33);
  a24=(a24-a34);
  a34=(a26*a01);
  a35=(a21*a33);
  a36=(a34*a35);
  a36=(-a36);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a24=(a24+a36);
  a36=(a18*a29);
  a24=(a24+a36);
  a36=(a22*a34);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a24=(a24+a36);
  a36=(a23*a35);
  a36=(-a36);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a24=(a24+a36);
  a36=(a33*a27);
  a37=(a23*a36);
  a24=(a24-a37);
  a24=(a00*a24);
  a37=arg[0]? arg[0][6] : 0;
  a38=arg[2]? arg[2][0] : 0;
  a39=(a33*a38);
  a37=(a37-a39);
  a39=(a18-a33);
  a40=arg[2]? arg[2][1] : 0;
  a41=(a39*a40);
  a37=(a37+a41);
  a41=(a23*a21);
  a42=(a04?a41:0);
  a42=(a04?a42:0);
  a43=(a23*a27);
  a42=(a42+a43);
  a42=(a42+a29);
  a44=(a34*a21);
  a45=(a04?a44:0);
  a45=(a04?a45:0);
  a42=(a42+a45);
  a45=(a37*a42);
  a24=(a24-a45);
  a45=arg[1]? arg[1][0] : 0;
  a46=cos(a11);
  a46=(a45*a46);
  a47=(a46*a40);
  a48=(a23*a40);
  a49=(a47+a48);
  a50=(a04?a22:0);
  a50=(a04?a50:0);
  a50=(a50+a28);
  a51=(-a35);
  a51=(a04?a51:0);
  a51=(a04?a51:0);
  a50=(a50+a51);
  a50=(a50-a36);
  a51=(a49*a50);
  a24=(a24-a51);
  a51=(a20*a46);
  a52=(a39*a51);
  a52=(-a52);
  a52=(a04?a52:0);
  a53=(-a20);
  a53=(a04?a53:0);
  a53=(a46+a53);
  a54=(a26*a53);
  a52=(a52-a54);
  a52=(a20*a52);
  a54=(a20*a39);
  a34=(a23+a34);
  a55=(a20*a34);
  a56=(a04?a55:0);
  a57=(a04?a19:0);
  a12=sin(a12);
  a12=(a07*a12);
  a57=(a57+a12);
  a58=(a26*a57);
  a56=(a56-a58);
  a59=(a54*a56);
  a52=(a52+a59);
  a52=(a04?a52:0);
  a59=(a26*a46);
  a60=(a39*a59);
  a56=(a56-a60);
  a53=(a20*a53);
  a53=(a04?a53:0);
  a56=(a56+a53);
  a56=(a26*a56);
  a52=(a52+a56);
  a55=(-a55);
  a55=(a04?a55:0);
  a58=(a58+a55);
  a57=(a20*a57);
  a57=(a04?a57:0);
  a34=(a26*a34);
  a57=(a57+a34);
  a57=(a39*a57);
  a58=(a58+a57);
  a58=(a26*a58);
  a52=(a52+a58);
  a58=(a24/a52);
  if (res[0]!=0) res[0][0]=a58;
  a49=(a39*a49);
  a58=(a20*a49);
  a57=(a37*a51);
  a58=(a58+a57);
  a57=(a46*a00);
  a57=(a57*a54);
  a58=(a58-a57);
  a58=(a04?a58:0);
  a57=(a58/a52);
  if (res[0]!=0) res[0][1]=a57;
  a44=(-a44);
  a44=(a04?a44:0);
  a44=(a04?a44:0);
  a44=(a44-a29);
  a41=(-a41);
  a41=(a04?a41:0);
  a41=(a04?a41:0);
  a44=(a44+a41);
  a44=(a44-a43);
  a43=(a46*a21);
  a43=(a04?a43:0);
  a43=(a04?a43:0);
  a44=(a44+a43);
  a27=(a46*a27);
  a44=(a44+a27);
  a27=(a37*a44);
  a43=(a27/a52);
  a43=(-a43);
  if (res[0]!=0) res[0][2]=a43;
  a49=(a26*a49);
  a00=(a00*a60);
  a49=(a49-a00);
  a37=(a37*a59);
  a49=(a49+a37);
  a37=(a49/a52);
  if (res[0]!=0) res[0][3]=a37;
  a37=(a50-a42);
  a00=(a37/a52);
  if (res[1]!=0) res[1][0]=a00;
  a54=(a51-a54);
  a54=(a04?a54:0);
  a00=(a54/a52);
  if (res[1]!=0) res[1][1]=a00;
  a00=(a44/a52);
  a00=(-a00);
  if (res[1]!=0) res[1][2]=a00;
  a00=(a26*a39);
  a00=(a59-a00);
  a60=(a00/a52);
  if (res[1]!=0) res[1][3]=a60;
  a60=(-a11);
  a43=sin(a60);
  a43=(a45*a43);
  a43=(a01+a43);
  a50=(a50*a43);
  a21=(a20*a21);
  a21=(a01*a21);
  a41=(a18*a21);
  a41=(a04?a41:0);
  a29=(a22*a12);
  a41=(a41+a29);
  a41=(a04?a41:0);
  a29=(a28*a19);
  a41=(a41+a29);
  a41=(a04?a41:0);
  a29=(a28*a12);
  a41=(a41+a29);
  a21=(a21*a33);
  a21=(-a21);
  a21=(a04?a21:0);
  a21=(a04?a21:0);
  a21=(a04?a21:0);
  a41=(a41+a21);
  a19=(a19*a36);
  a19=(-a19);
  a19=(a04?a19:0);
  a41=(a41+a19);
  a19=(a12*a35);
  a19=(-a19);
  a19=(a04?a19:0);
  a19=(a04?a19:0);
  a41=(a41+a19);
  a19=(a12*a36);
  a41=(a41-a19);
  a50=(a50-a41);
  a19=(a50/a52);
  if (res[1]!=0) res[1][4]=a19;
  a19=(a39*a43);
  a21=(a20*a19);
  a21=(-a21);
  a21=(a04?a21:0);
  a29=(a20*a12);
  a57=(a18*a29);
  a57=(a04?a57:0);
  a34=(a18*a59);
  a57=(a57-a34);
  a22=(a22*a01);
  a22=(a04?a22:0);
  a22=(a04?a22:0);
  a57=(a57+a22);
  a28=(a28*a01);
  a57=(a57+a28);
  a28=(a26*a23);
  a22=(a28*a33);
  a57=(a57-a22);
  a28=(a18*a28);
  a57=(a57+a28);
  a28=(a59*a33);
  a57=(a57+a28);
  a29=(a29*a33);
  a29=(-a29);
  a29=(a04?a29:0);
  a57=(a57+a29);
  a35=(a35*a01);
  a35=(-a35);
  a35=(a04?a35:0);
  a35=(a04?a35:0);
  a57=(a57+a35);
  a36=(a36*a01);
  a57=(a57-a36);
  a21=(a21+a57);
  a36=(a21/a52);
  if (res[1]!=0) res[1][5]=a36;
  a36=0.;
  if (res[1]!=0) res[1][6]=a36;
  a35=(a18*a51);
  a29=(a20*a23);
  a28=(a29*a33);
  a35=(a35+a28);
  a35=(a04?a35:0);
  a28=(a26*a12);
  a22=(a28*a33);
  a35=(a35-a22);
  a29=(a18*a29);
  a29=(-a29);
  a29=(a04?a29:0);
  a35=(a35+a29);
  a28=(a18*a28);
  a35=(a35+a28);
  a28=(a51*a33);
  a28=(-a28);
  a28=(a04?a28:0);
  a35=(a35+a28);
  a19=(a26*a19);
  a19=(a35-a19);
  a28=(a19/a52);
  if (res[1]!=0) res[1][7]=a28;
  if (res[1]!=0) res[1][8]=a36;
  if (res[1]!=0) res[1][9]=a36;
  if (res[1]!=0) res[1][10]=a36;
  if (res[1]!=0) res[1][11]=a36;
  a17=(-a17);
  a28=sin(a17);
  a28=(a05*a28);
  a28=(a01+a28);
  a30=(-a30);
  a29=sin(a30);
  a29=(a32*a29);
  a28=(a28-a29);
  a42=(a42*a28);
  a42=(a42-a41);
  a41=(a42/a52);
  if (res[1]!=0) res[1][12]=a41;
  a51=(a51*a28);
  a51=(-a51);
  a51=(a04?a51:0);
  a57=(a57+a51);
  a51=(a57/a52);
  if (res[1]!=0) res[1][13]=a51;
  a51=(a44*a28);
  a41=(a51/a52);
  if (res[1]!=0) res[1][14]=a41;
  a59=(a59*a28);
  a35=(a35-a59);
  a59=(a35/a52);
  if (res[1]!=0) res[1][15]=a59;
  a59=arg[0]? arg[0][10] : 0;
  a41=arg[5]? arg[5][0] : 0;
  a29=arg[0]? arg[0][9] : 0;
  a22=arg[0]? arg[0][7] : 0;
  a06=(a16-a06);
  a22=(a22-a06);
  a22=(a22-a11);
  a34=arg[0]? arg[0][8] : 0;
  a34=(a22-a34);
  a55=arg[3]? arg[3][0] : 0;
  a34=(a34*a55);
  a29=(a29?a34:0);
  a41=(a41+a29);
  a29=casadi_fmax(a36,a41);
  a59=(a59?a29:0);
  a29=arg[0]? arg[0][11] : 0;
  a29=(a29?a41:0);
  a59=(a59+a29);
  if (res[2]!=0) res[2][0]=a59;
  a29=-1.5707963267948966e+00;
  a03=(a03?a29:0);
  a20=acos(a20);
  a20=(-a20);
  a04=(a04?a20:0);
  a03=(a03+a04);
  if (res[3]!=0) res[3][0]=a03;
  if (res[4]!=0) res[4][0]=a60;
  a60=(-a13);
  if (res[4]!=0) res[4][1]=a60;
  if (res[4]!=0) res[4][2]=a17;
  if (res[4]!=0) res[4][3]=a30;
  if (res[5]!=0) res[5][0]=a22;
  if (res[6]!=0) res[6][0]=a36;
  a02=(a02+a01);
  if (res[6]!=0) res[6][1]=a02;
  a13=cos(a13);
  a07=(a07*a13);
  a07=(a46-a07);
  if (res[6]!=0) res[6][2]=a07;
  a11=sin(a11);
  a45=(a45*a11);
  a02=(a02-a45);
  a14=(a14+a02);
  if (res[6]!=0) res[6][3]=a14;
  a14=arg[0]? arg[0][12] : 0;
  a45=(a14-a16);
  a11=cos(a45);
  a11=(a32*a11);
  a11=(a46-a11);
  a13=cos(a06);
  a13=(a05*a13);
  a13=(a11+a13);
  if (res[6]!=0) res[6][4]=a13;
  a45=sin(a45);
  a45=(a32*a45);
  a45=(a02+a45);
  a06=sin(a06);
  a05=(a05*a06);
  a05=(a45+a05);
  if (res[6]!=0) res[6][5]=a05;
  if (res[6]!=0) res[6][6]=a11;
  if (res[6]!=0) res[6][7]=a45;
  if (res[6]!=0) res[6][8]=a46;
  if (res[6]!=0) res[6][9]=a02;
  a02=3.1415926535897931e+00;
  a02=(a02+a10);
  a02=(a02-a08);
  if (res[7]!=0) res[7][0]=a02;
  a16=(a16+a14);
  a16=(-a16);
  if (res[7]!=0) res[7][1]=a16;
  if (res[8]!=0) res[8][0]=a36;
  if (res[8]!=0) res[8][1]=a25;
  a46=(-a46);
  if (res[8]!=0) res[8][2]=a46;
  if (res[8]!=0) res[8][3]=a36;
  a46=sin(a03);
  a16=(-a46);
  if (res[8]!=0) res[8][4]=a16;
  a03=cos(a03);
  if (res[8]!=0) res[8][5]=a03;
  a14=(a01*a03);
  a14=(a14+a12);
  a12=(a14*a46);
  a02=(a01*a46);
  a23=(a23-a02);
  a02=(a23*a03);
  a12=(a12+a02);
  a12=(-a12);
  if (res[8]!=0) res[8][6]=a12;
  if (res[8]!=0) res[8][7]=a36;
  if (res[8]!=0) res[8][8]=a36;
  if (res[8]!=0) res[8][9]=a25;
  if (res[8]!=0) res[8][10]=a36;
  a33=(a33-a18);
  if (res[8]!=0) res[8][11]=a33;
  a33=-1.;
  if (res[8]!=0) res[8][12]=a33;
  if (res[8]!=0) res[8][13]=a36;
  a43=(-a43);
  if (res[8]!=0) res[8][14]=a43;
  if (res[8]!=0) res[8][15]=a36;
  a43=(-a03);
  if (res[8]!=0) res[8][16]=a43;
  if (res[8]!=0) res[8][17]=a16;
  a23=(a23*a46);
  a14=(a14*a03);
  a23=(a23-a14);
  if (res[8]!=0) res[8][18]=a23;
  if (res[8]!=0) res[8][19]=a36;
  if (res[8]!=0) res[8][20]=a33;
  if (res[8]!=0) res[8][21]=a36;
  if (res[8]!=0) res[8][22]=a36;
  a28=(-a28);
  if (res[8]!=0) res[8][23]=a28;
  if (res[9]!=0) res[9][0]=a36;
  a28=arg[0]? arg[0][13] : 0;
  if (res[9]!=0) res[9][1]=a28;
  a48=(a59-a48);
  a48=(a48-a47);
  if (res[9]!=0) res[9][2]=a48;
  a31=(a31*a38);
  a31=(a31*a32);
  a32=arg[0]? arg[0][14] : 0;
  a59=(a59+a32);
  a40=(a40*a39);
  a59=(a59+a40);
  a31=(a31-a59);
  if (res[9]!=0) res[9][3]=a31;
  a31=(-a09);
  if (res[10]!=0) res[10][0]=a31;
  a31=(-a15);
  if (res[10]!=0) res[10][1]=a31;
  a26=casadi_fabs(a26);
  a01=(a01*a26);
  a07=(a07-a01);
  if (res[11]!=0) res[11][0]=a07;
  if (res[11]!=0) res[11][1]=a25;
  a09=casadi_fabs(a09);
  a09=(a09<=a25);
  a09=(!a09);
  a09=(a09?a25:0);
  a15=casadi_fabs(a15);
  a15=(a15<=a25);
  a15=(!a15);
  a01=2.;
  a15=(a15?a01:0);
  a09=(a09+a15);
  a15=64.;
  a07=(a36<=a07);
  a07=(a07?a25:0);
  a07=(a25-a07);
  a15=(a15*a07);
  a09=(a09+a15);
  a15=128.;
  a36=(a52!=a36);
  a52=casadi_fabs(a52);
  a07=casadi_inf;
  a52=(a52<a07);
  a35=casadi_fabs(a35);
  a35=(a35<a07);
  a51=casadi_fabs(a51);
  a51=(a51<a07);
  a57=casadi_fabs(a57);
  a57=(a57<a07);
  a42=casadi_fabs(a42);
  a42=(a42<a07);
  a19=casadi_fabs(a19);
  a19=(a19<a07);
  a21=casadi_fabs(a21);
  a21=(a21<a07);
  a50=casadi_fabs(a50);
  a50=(a50<a07);
  a00=casadi_fabs(a00);
  a00=(a00<a07);
  a44=casadi_fabs(a44);
  a44=(a44<a07);
  a54=casadi_fabs(a54);
  a54=(a54<a07);
  a37=casadi_fabs(a37);
  a37=(a37<a07);
  a49=casadi_fabs(a49);
  a49=(a49<a07);
  a27=casadi_fabs(a27);
  a27=(a27<a07);
  a58=casadi_fabs(a58);
  a58=(a58<a07);
  a24=casadi_fabs(a24);
  a24=(a24<a07);
  a24=(a24?a25:0);
  a58=(a58?a24:0);
  a27=(a27?a58:0);
  a49=(a49?a27:0);
  a37=(a37?a49:0);
  a54=(a54?a37:0);
  a44=(a44?a54:0);
  a00=(a00?a44:0);
  a50=(a50?a00:0);
  a21=(a21?a50:0);
  a19=(a19?a21:0);
  a42=(a42?a19:0);
  a57=(a57?a42:0);
  a51=(a51?a57:0);
  a35=(a35?a51:0);
  a52=(a52?a35:0);
  a36=(a36?a52:0);
  a25=(a25-a36);
  a15=(a15*a25);
  a09=(a09+a15);
  a15=arg[0]? arg[0][15] : 0;
  a09=(a09+a15);
  if (res[12]!=0) res[12][0]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f44(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_B_bogie_forward:(c[16x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f45(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f45(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s36;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 61;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 61*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_B_bogie_forward:(c[16x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f46(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f46(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s41;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 61;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 61*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_bogie_forward_consts:(geom[7],loads[3],spring[2])->(c[16]) */
static int casadi_f47(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][3]=a08;
  a06=arg[0]? arg[0][4] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][4]=a06;
  a06=arg[1]? arg[1][0] : 0;
  a07=3.;
  a09=arg[1]? arg[1][1] : 0;
  a10=(a07*a09);
  a10=(a06+a10);
  if (res[0]!=0) res[0][5]=a10;
  a10=arg[1]? arg[1][2] : 0;
  a11=(a06*a10);
  if (res[0]!=0) res[0][6]=a11;
  a11=-3.1415926535897931e+00;
  a12=(a04+a11);
  if (res[0]!=0) res[0][7]=a12;
  a11=(a04+a11);
  a12=sin(a02);
  a12=(a12*a01);
  a12=(-a12);
  a13=cos(a02);
  a13=(a01*a13);
  a00=(a00-a13);
  a12=atan2(a12,a00);
  a02=(a12-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a00=sin(a04);
  a13=casadi_sq(a00);
  a14=casadi_sq(a03);
  a13=(a13*a14);
  a02=(a02+a13);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a03);
  a00=atan2(a00,a05);
  a01=(a01-a00);
  a11=(a11-a01);
  a11=(a11-a12);
  if (res[0]!=0) res[0][8]=a11;
  a12=arg[2]? arg[2][0] : 0;
  a01=0.;
  a00=(a12==a01);
  a00=(!a00);
  if (res[0]!=0) res[0][9]=a00;
  a00=arg[2]? arg[2][1] : 0;
  a00=(a01<a00);
  if (res[0]!=0) res[0][10]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][11]=a00;
  a08=(a08+a04);
  if (res[0]!=0) res[0][12]=a08;
  a07=(a07*a09);
  a07=(a06+a07);
  if (res[0]!=0) res[0][13]=a07;
  a06=(a06*a10);
  if (res[0]!=0) res[0][14]=a06;
  a06=256.;
  a10=1.;
  a12=(a12==a01);
  a01=(a12?a10:0);
  a12=(!a12);
  a11=casadi_fabs(a11);
  a07=casadi_inf;
  a11=(a11<a07);
  a11=(a11?a10:0);
  a12=(a12?a11:0);
  a01=(a01+a12);
  a10=(a10-a01);
  a06=(a06*a10);
  if (res[0]!=0) res[0][15]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f47(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_bogie_forward:(c[13],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f48(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[5]? arg[5][0] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a02=(a01/a02);
  a03=casadi_fabs(a02);
  a04=1.;
  a03=(a03<=a04);
  a03=(!a03);
  a03=(a03?a04:0);
  a05=arg[1]? arg[1][1] : 0;
  a06=arg[0]? arg[0][1] : 0;
  a02=asin(a02);
  a06=(a06+a02);
  a02=arg[1]? arg[1][5] : 0;
  a07=(a06-a02);
  a08=sin(a07);
  a08=(a05*a08);
  a09=arg[0]? arg[0][2] : 0;
  a08=(a08/a09);
  a09=casadi_fabs(a08);
  a09=(a09<=a04);
  a09=(!a09);
  a10=2.;
  a09=(a09?a10:0);
  a03=(a03+a09);
  a09=64.;
  a10=0.;
  a11=arg[1]? arg[1][0] : 0;
  a12=cos(a06);
  a12=(a11*a12);
  a07=cos(a07);
  a07=(a05*a07);
  a07=(a12-a07);
  a13=arg[1]? arg[1][4] : 0;
  a14=(a13<=a01);
  a15=(a14?a04:0);
  a14=(!a14);
  a01=(a13-a01);
  a16=casadi_sq(a01);
  a17=arg[0]? arg[0][3] : 0;
  a16=(a16/a17);
  a16=(a04-a16);
  a16=sqrt(a16);
  a16=(a14?a16:0);
  a15=(a15+a16);
  a16=casadi_fabs(a15);
  a16=(a13*a16);
  a07=(a07-a16);
  a07=(a10<=a07);
  a07=(a07?a04:0);
  a07=(a04-a07);
  a09=(a09*a07);
  a03=(a03+a09);
  a09=128.;
  a07=(a01/a13);
  a16=arg[1]? arg[1][2] : 0;
  a17=arg[0]? arg[0][4] : 0;
  a08=asin(a08);
  a18=(a17-a08);
  a19=-3.1415926535897931e+00;
  a18=(a18+a19);
  a19=cos(a18);
  a19=(a16*a19);
  a20=arg[1]? arg[1][6] : 0;
  a20=(a18+a20);
  a21=cos(a20);
  a22=arg[1]? arg[1][3] : 0;
  a21=(a21*a22);
  a23=(a19-a21);
  a24=(a07*a12);
  a25=(a23*a24);
  a25=(-a25);
  a25=(a14?a25:0);
  a26=(-a07);
  a26=(a14?a26:0);
  a26=(a12+a26);
  a27=(a15*a26);
  a25=(a25-a27);
  a25=(a07*a25);
  a27=(a07*a23);
  a02=(a02-a06);
  a28=cos(a02);
  a28=(a05*a28);
  a29=(a15*a13);
  a30=(a28+a29);
  a31=(a07*a30);
  a32=(a14?a31:0);
  a33=(a14?a01:0);
  a02=sin(a02);
  a05=(a05*a02);
  a33=(a33+a05);
  a02=(a15*a33);
  a32=(a32-a02);
  a34=(a27*a32);
  a25=(a25+a34);
  a25=(a14?a25:0);
  a34=(a15*a12);
  a35=(a23*a34);
  a32=(a32-a35);
  a26=(a07*a26);
  a26=(a14?a26:0);
  a32=(a32+a26);
  a32=(a15*a32);
  a25=(a25+a32);
  a31=(-a31);
  a31=(a14?a31:0);
  a02=(a02+a31);
  a33=(a07*a33);
  a33=(a14?a33:0);
  a30=(a15*a30);
  a33=(a33+a30);
  a33=(a23*a33);
  a02=(a02+a33);
  a02=(a15*a02);
  a25=(a25+a02);
  a02=(a25!=a10);
  a33=casadi_fabs(a25);
  a30=casadi_inf;
  a33=(a33<a30);
  a31=(a19*a24);
  a32=(a07*a28);
  a26=(a32*a21);
  a31=(a31+a26);
  a31=(a14?a31:0);
  a26=(a15*a05);
  a36=(a26*a21);
  a31=(a31-a36);
  a32=(a19*a32);
  a32=(-a32);
  a32=(a14?a32:0);
  a31=(a31+a32);
  a26=(a19*a26);
  a31=(a31+a26);
  a26=(a24*a21);
  a26=(-a26);
  a26=(a14?a26:0);
  a31=(a31+a26);
  a18=(-a18);
  a18=sin(a18);
  a16=(a16*a18);
  a16=(a13+a16);
  a20=(-a20);
  a20=sin(a20);
  a22=(a22*a20);
  a16=(a16-a22);
  a22=(a34*a16);
  a22=(a31-a22);
  a20=casadi_fabs(a22);
  a20=(a20<a30);
  a18=casadi_sq(a07);
  a26=(a29*a18);
  a32=(-a26);
  a32=(a14?a32:0);
  a32=(a14?a32:0);
  a36=casadi_sq(a15);
  a37=(a15*a36);
  a37=(a13*a37);
  a32=(a32-a37);
  a38=(a28*a18);
  a39=(-a38);
  a39=(a14?a39:0);
  a39=(a14?a39:0);
  a32=(a32+a39);
  a39=(a28*a36);
  a32=(a32-a39);
  a40=(a12*a18);
  a40=(a14?a40:0);
  a40=(a14?a40:0);
  a32=(a32+a40);
  a40=(a12*a36);
  a32=(a32+a40);
  a40=(a32*a16);
  a41=casadi_fabs(a40);
  a41=(a41<a30);
  a42=(a07*a05);
  a43=(a19*a42);
  a43=(a14?a43:0);
  a44=(a19*a34);
  a43=(a43-a44);
  a44=(a19*a18);
  a45=(a44*a13);
  a45=(a14?a45:0);
  a45=(a14?a45:0);
  a43=(a43+a45);
  a45=(a19*a36);
  a46=(a45*a13);
  a43=(a43+a46);
  a46=(a15*a28);
  a47=(a46*a21);
  a43=(a43-a47);
  a46=(a19*a46);
  a43=(a43+a46);
  a46=(a34*a21);
  a43=(a43+a46);
  a42=(a42*a21);
  a42=(-a42);
  a42=(a14?a42:0);
  a43=(a43+a42);
  a42=(a18*a21);
  a46=(a42*a13);
  a46=(-a46);
  a46=(a14?a46:0);
  a46=(a14?a46:0);
  a43=(a43+a46);
  a36=(a21*a36);
  a46=(a36*a13);
  a43=(a43-a46);
  a46=(a24*a16);
  a46=(-a46);
  a46=(a14?a46:0);
  a46=(a43+a46);
  a47=casadi_fabs(a46);
  a47=(a47<a30);
  a38=(a14?a38:0);
  a38=(a14?a38:0);
  a38=(a38+a39);
  a38=(a38+a37);
  a26=(a14?a26:0);
  a26=(a14?a26:0);
  a38=(a38+a26);
  a16=(a38*a16);
  a18=(a07*a18);
  a18=(a13*a18);
  a26=(a19*a18);
  a26=(a14?a26:0);
  a39=(a44*a05);
  a26=(a26+a39);
  a26=(a14?a26:0);
  a39=(a45*a01);
  a26=(a26+a39);
  a26=(a14?a26:0);
  a39=(a45*a05);
  a26=(a26+a39);
  a18=(a18*a21);
  a18=(-a18);
  a18=(a14?a18:0);
  a18=(a14?a18:0);
  a18=(a14?a18:0);
  a26=(a26+a18);
  a01=(a01*a36);
  a01=(-a01);
  a01=(a14?a01:0);
  a26=(a26+a01);
  a01=(a05*a42);
  a01=(-a01);
  a01=(a14?a01:0);
  a01=(a14?a01:0);
  a26=(a26+a01);
  a05=(a05*a36);
  a26=(a26-a05);
  a16=(a16-a26);
  a05=casadi_fabs(a16);
  a05=(a05<a30);
  a01=(-a06);
  a01=sin(a01);
  a11=(a11*a01);
  a13=(a13+a11);
  a11=(a23*a13);
  a01=(a15*a11);
  a31=(a31-a01);
  a01=casadi_fabs(a31);
  a01=(a01<a30);
  a11=(a07*a11);
  a11=(-a11);
  a11=(a14?a11:0);
  a11=(a11+a43);
  a43=casadi_fabs(a11);
  a43=(a43<a30);
  a18=(a14?a44:0);
  a18=(a14?a18:0);
  a18=(a18+a45);
  a39=(-a42);
  a39=(a14?a39:0);
  a39=(a14?a39:0);
  a18=(a18+a39);
  a18=(a18-a36);
  a13=(a18*a13);
  a13=(a13-a26);
  a26=casadi_fabs(a13);
  a26=(a26<a30);
  a39=(a15*a23);
  a39=(a34-a39);
  a48=casadi_fabs(a39);
  a48=(a48<a30);
  a49=casadi_fabs(a32);
  a49=(a49<a30);
  a50=(a24-a27);
  a51=(a14?a50:0);
  a51=casadi_fabs(a51);
  a51=(a51<a30);
  a52=(a18-a38);
  a53=casadi_fabs(a52);
  a53=(a53<a30);
  a54=arg[2]? arg[2][1] : 0;
  a55=(a12*a54);
  a56=(a28*a54);
  a55=(a55+a56);
  a56=(a23*a55);
  a57=(a15*a56);
  a58=arg[0]? arg[0][5] : 0;
  a35=(a58*a35);
  a57=(a57-a35);
  a35=arg[0]? arg[0][6] : 0;
  a59=arg[2]? arg[2][0] : 0;
  a59=(a21*a59);
  a35=(a35-a59);
  a23=(a23*a54);
  a35=(a35+a23);
  a34=(a35*a34);
  a57=(a57+a34);
  a34=casadi_fabs(a57);
  a34=(a34<a30);
  a23=(a35*a32);
  a54=casadi_fabs(a23);
  a54=(a54<a30);
  a56=(a07*a56);
  a24=(a35*a24);
  a56=(a56+a24);
  a12=(a12*a58);
  a12=(a12*a27);
  a56=(a56-a12);
  a56=(a14?a56:0);
  a12=casadi_fabs(a56);
  a12=(a12<a30);
  a27=(a44*a28);
  a27=(a14?a27:0);
  a27=(a14?a27:0);
  a45=(a45*a28);
  a27=(a27+a45);
  a21=(a37*a21);
  a27=(a27-a21);
  a21=(a29*a42);
  a21=(-a21);
  a21=(a14?a21:0);
  a21=(a14?a21:0);
  a27=(a27+a21);
  a19=(a19*a37);
  a27=(a27+a19);
  a44=(a44*a29);
  a44=(a14?a44:0);
  a44=(a14?a44:0);
  a27=(a27+a44);
  a42=(a28*a42);
  a42=(-a42);
  a42=(a14?a42:0);
  a42=(a14?a42:0);
  a27=(a27+a42);
  a28=(a28*a36);
  a27=(a27-a28);
  a58=(a58*a27);
  a35=(a35*a38);
  a58=(a58-a35);
  a55=(a55*a18);
  a58=(a58-a55);
  a55=casadi_fabs(a58);
  a55=(a55<a30);
  a55=(a55?a04:0);
  a12=(a12?a55:0);
  a54=(a54?a12:0);
  a34=(a34?a54:0);
  a53=(a53?a34:0);
  a51=(a51?a53:0);
  a49=(a49?a51:0);
  a48=(a48?a49:0);
  a26=(a26?a48:0);
  a43=(a43?a26:0);
  a01=(a01?a43:0);
  a05=(a05?a01:0);
  a47=(a47?a05:0);
  a41=(a41?a47:0);
  a20=(a20?a41:0);
  a33=(a33?a20:0);
  a02=(a02?a33:0);
  a04=(a04-a02);
  a09=(a09*a04);
  a03=(a03+a09);
  a09=arg[0]? arg[0][7] : 0;
  a03=(a03+a09);
  a09=(a03==a10);
  a09=(!a09);
  a04=casadi_nan;
  a09=(a09?a04:0);
  a04=(a00+a09);
  if (res[0]!=0) res[0][0]=a04;
  a02=arg[0]? arg[0][11] : 0;
  a33=arg[6]? arg[6][0] : 0;
  a20=arg[0]? arg[0][10] : 0;
  a41=arg[0]? arg[0][8] : 0;
  a08=(a08-a17);
  a41=(a41-a08);
  a41=(a41-a06);
  a06=arg[0]? arg[0][9] : 0;
  a41=(a41-a06);
  a06=arg[3]? arg[3][0] : 0;
  a41=(a41*a06);
  a20=(a20?a41:0);
  a33=(a33+a20);
  a20=casadi_fmax(a10,a33);
  a02=(a02?a20:0);
  a20=arg[0]? arg[0][12] : 0;
  a20=(a20?a33:0);
  a02=(a02+a20);
  a39=(a39*a02);
  a31=(a31*a00);
  a39=(a39+a31);
  a31=arg[7]? arg[7][2] : 0;
  a22=(a22*a31);
  a39=(a39+a22);
  a57=(a57+a39);
  a57=(a57/a25);
  a57=(a57+a09);
  if (res[0]!=0) res[0][1]=a57;
  a39=(a31+a09);
  if (res[0]!=0) res[0][2]=a39;
  a52=(a52*a02);
  a13=(a13*a00);
  a52=(a52+a13);
  a16=(a16*a31);
  a52=(a52+a16);
  a58=(a58+a52);
  a58=(a58/a25);
  a58=(a58+a09);
  if (res[1]!=0) res[1][0]=a58;
  a50=(a50*a02);
  a50=(a14?a50:0);
  a11=(a11*a00);
  a50=(a50+a11);
  a46=(a46*a31);
  a50=(a50+a46);
  a56=(a56+a50);
  a56=(a56/a25);
  a56=(a56+a09);
  a50=(a07*a56);
  a50=(a14?a50:0);
  a46=(a15*a57);
  a50=(a50+a46);
  if (res[1]!=0) res[1][1]=a50;
  a40=(a40*a31);
  a32=(a32*a02);
  a40=(a40-a32);
  a40=(a40-a23);
  a40=(a40/a25);
  a40=(a40+a09);
  if (res[1]!=0) res[1][2]=a40;
  a15=(a56*a15);
  a07=(a07*a57);
  a07=(-a07);
  a14=(a14?a07:0);
  a15=(a15+a14);
  if (res[2]!=0) res[2][0]=a15;
  if (res[3]!=0) res[3][0]=a02;
  a02=(a58<=a10);
  a02=(!a02);
  a15=arg[4]? arg[4][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a07=(a58*a14);
  a07=(a15+a07);
  a02=(a02?a07:0);
  a04=casadi_fabs(a04);
  a02=(a02-a04);
  if (res[4]!=0) res[4][0]=a02;
  if (res[4]!=0) res[4][1]=a58;
  a04=(a56*a14);
  a57=casadi_fabs(a57);
  a04=(a04-a57);
  if (res[4]!=0) res[4][2]=a04;
  if (res[4]!=0) res[4][3]=a56;
  a10=(a40<=a10);
  a10=(!a10);
  a14=(a40*a14);
  a15=(a15+a14);
  a10=(a10?a15:0);
  a39=casadi_fabs(a39);
  a10=(a10-a39);
  if (res[4]!=0) res[4][4]=a10;
  if (res[4]!=0) res[4][5]=a40;
  a02=casadi_fmin(a02,a58);
  a02=casadi_fmin(a02,a04);
  a02=casadi_fmin(a02,a56);
  a02=casadi_fmin(a02,a10);
  a02=casadi_fmin(a02,a40);
  a02=(a02+a09);
  if (res[5]!=0) res[5][0]=a02;
  if (res[6]!=0) res[6][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f48(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s47;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_B_bogie_forward:(c[13x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f49(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=13;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f49(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s48;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_B_bogie_forward:(c[13x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=13;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f50(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s49;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[13]) */
static int casadi_f51(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[0]? arg[0][4] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][3]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][4]=a08;
  a08=arg[1]? arg[1][0] : 0;
  a06=3.;
  a07=arg[1]? arg[1][1] : 0;
  a06=(a06*a07);
  a06=(a08+a06);
  if (res[0]!=0) res[0][5]=a06;
  a06=arg[1]? arg[1][2] : 0;
  a08=(a08*a06);
  if (res[0]!=0) res[0][6]=a08;
  a08=256.;
  a06=1.;
  a07=arg[2]? arg[2][0] : 0;
  a09=0.;
  a10=(a07==a09);
  a11=(a10?a06:0);
  a10=(!a10);
  a12=-3.1415926535897931e+00;
  a13=(a04+a12);
  a14=sin(a02);
  a14=(a14*a01);
  a14=(-a14);
  a15=cos(a02);
  a15=(a01*a15);
  a00=(a00-a15);
  a14=atan2(a14,a00);
  a02=(a14-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a00=sin(a04);
  a15=casadi_sq(a00);
  a16=casadi_sq(a03);
  a15=(a15*a16);
  a02=(a02+a15);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a03);
  a00=atan2(a00,a05);
  a01=(a01-a00);
  a13=(a13-a01);
  a13=(a13-a14);
  a14=casadi_fabs(a13);
  a01=casadi_inf;
  a14=(a14<a01);
  a14=(a14?a06:0);
  a10=(a10?a14:0);
  a11=(a11+a10);
  a06=(a06-a11);
  a08=(a08*a06);
  if (res[0]!=0) res[0][7]=a08;
  a04=(a04+a12);
  if (res[0]!=0) res[0][8]=a04;
  if (res[0]!=0) res[0][9]=a13;
  a07=(a07==a09);
  a07=(!a07);
  if (res[0]!=0) res[0][10]=a07;
  a07=arg[2]? arg[2][1] : 0;
  a09=(a09<a07);
  if (res[0]!=0) res[0][11]=a09;
  a09=(!a09);
  if (res[0]!=0) res[0][12]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f51(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s47;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_bogie_forward:(c[37],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f52(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a04=(a00-a01);
  a05=(a04/a00);
  a06=casadi_sq(a05);
  a07=arg[0]? arg[0][2] : 0;
  a08=arg[0]? arg[0][0] : 0;
  a09=(a08-a01);
  a10=arg[0]? arg[0][1] : 0;
  a09=(a09/a10);
  a10=asin(a09);
  a11=(a07-a10);
  a12=-3.1415926535897931e+00;
  a11=(a11+a12);
  a12=arg[1]? arg[1][6] : 0;
  a12=(a11+a12);
  a13=cos(a12);
  a14=arg[1]? arg[1][3] : 0;
  a15=(a13*a14);
  a16=(a06*a15);
  a17=1.;
  a18=(a02?a17:0);
  a19=casadi_sq(a04);
  a20=arg[0]? arg[0][3] : 0;
  a19=(a19/a20);
  a19=(a17-a19);
  a19=sqrt(a19);
  a19=(a03?a19:0);
  a18=(a18+a19);
  a19=(a18*a00);
  a20=(a19*a06);
  a16=(a16-a20);
  a16=(a03?a16:0);
  a16=(a03?a16:0);
  a20=casadi_sq(a18);
  a21=(a20*a15);
  a16=(a16+a21);
  a21=(a18*a20);
  a21=(a00*a21);
  a16=(a16-a21);
  a21=arg[1]? arg[1][2] : 0;
  a22=cos(a11);
  a22=(a21*a22);
  a23=(a06*a22);
  a23=(-a23);
  a23=(a03?a23:0);
  a23=(a03?a23:0);
  a16=(a16+a23);
  a23=(a20*a22);
  a16=(a16-a23);
  a23=arg[0]? arg[0][4] : 0;
  a23=(a16*a23);
  a24=arg[0]? arg[0][6] : 0;
  a25=arg[0]? arg[0][5] : 0;
  a25=(a16*a25);
  a26=(a24*a25);
  a26=(a23-a26);
  a27=arg[0]? arg[0][8] : 0;
  a28=arg[0]? arg[0][7] : 0;
  a29=arg[2]? arg[2][1] : 0;
  a30=(a22-a15);
  a29=(a29*a30);
  a28=(a28+a29);
  a30=arg[2]? arg[2][0] : 0;
  a13=(a13*a30);
  a13=(a13*a14);
  a28=(a28-a13);
  a30=(a27*a28);
  a31=(a03?a06:0);
  a31=(a03?a31:0);
  a31=(a31+a20);
  a30=(a30*a31);
  a32=arg[1]? arg[1][1] : 0;
  a30=(a30*a32);
  a26=(a26-a30);
  a19=(a15-a19);
  a19=(a19-a22);
  a30=(a18*a19);
  a33=(a03?a04:0);
  a11=(-a11);
  a34=sin(a11);
  a34=(a21*a34);
  a33=(a33+a34);
  a12=(-a12);
  a35=sin(a12);
  a36=(a35*a14);
  a33=(a33-a36);
  a37=(a05*a33);
  a37=(-a37);
  a37=(a03?a37:0);
  a30=(a30+a37);
  a37=(a17+a30);
  a38=arg[0]? arg[0][9] : 0;
  a19=(a05*a19);
  a19=(a03?a19:0);
  a33=(a18*a33);
  a19=(a19+a33);
  a19=(a05*a19);
  a33=(a38*a19);
  a33=(a03?a33:0);
  a39=(a18*a24);
  a33=(a33-a39);
  a37=(a37*a33);
  a33=(a18*a38);
  a40=(a05*a27);
  a40=(a40*a32);
  a40=(a03?a40:0);
  a40=(a30+a40);
  a40=(a33*a40);
  a37=(a37+a40);
  a30=(a38*a30);
  a30=(a24+a30);
  a19=(a19*a30);
  a19=(-a19);
  a19=(a03?a19:0);
  a37=(a37+a19);
  a19=(a18*a27);
  a19=(a19*a32);
  a30=-1.;
  a40=(a05*a38);
  a41=(a03?a40:0);
  a41=(a30+a41);
  a19=(a19*a41);
  a37=(a37-a19);
  a19=(a26/a37);
  if (res[0]!=0) res[0][0]=a19;
  a25=(a25*a38);
  a25=(a25-a23);
  a23=(a38*a31);
  a19=(a23*a28);
  a25=(a25+a19);
  a19=(a25/a37);
  if (res[0]!=0) res[0][1]=a19;
  a19=(a05*a28);
  a41=arg[0]? arg[0][10] : 0;
  a19=(a19*a41);
  a19=(-a19);
  a19=(a03?a19:0);
  a42=(a19/a37);
  if (res[0]!=0) res[0][2]=a42;
  a42=(a18*a41);
  a28=(a42*a28);
  a43=(a28/a37);
  a43=(-a43);
  if (res[0]!=0) res[0][3]=a43;
  a31=(a31*a27);
  a32=(a32*a31);
  a32=(a16+a32);
  a31=(a32/a37);
  a31=(-a31);
  if (res[1]!=0) res[1][0]=a31;
  a23=(a16+a23);
  a31=(a23/a37);
  if (res[1]!=0) res[1][1]=a31;
  a41=(a41*a05);
  a41=(-a41);
  a41=(a03?a41:0);
  a31=(a41/a37);
  if (res[1]!=0) res[1][2]=a31;
  a31=(a42/a37);
  a31=(-a31);
  if (res[1]!=0) res[1][3]=a31;
  a31=arg[0]? arg[0][11] : 0;
  a31=(a16*a31);
  a04=(a04*a20);
  a27=(a34*a06);
  a27=(a03?a27:0);
  a04=(a04+a27);
  a04=(a03?a04:0);
  a27=(a34*a20);
  a04=(a04+a27);
  a27=(a05*a06);
  a27=(a00*a27);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a04=(a04+a27);
  a27=(a36*a06);
  a27=(-a27);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a04=(a04+a27);
  a27=(a36*a20);
  a04=(a04-a27);
  a27=(a24*a04);
  a43=(a31+a27);
  a44=(a43/a37);
  a44=(-a44);
  if (res[1]!=0) res[1][4]=a44;
  a38=(a38*a04);
  a31=(a38+a31);
  a04=(a31/a37);
  if (res[1]!=0) res[1][5]=a04;
  a24=(a05*a24);
  a04=(a36*a24);
  a44=(a34*a40);
  a04=(a04+a44);
  a44=arg[0]? arg[0][12] : 0;
  a45=(a06*a44);
  a45=(a03?a45:0);
  a04=(a04+a45);
  a04=(a03?a04:0);
  a44=(a44*a20);
  a04=(a04+a44);
  a44=(a33*a15);
  a04=(a04-a44);
  a44=(a39*a22);
  a04=(a04-a44);
  a44=(a36*a40);
  a44=(-a44);
  a44=(a03?a44:0);
  a04=(a04+a44);
  a44=(a34*a24);
  a44=(-a44);
  a44=(a03?a44:0);
  a04=(a04+a44);
  a44=arg[0]? arg[0][13] : 0;
  a06=(a06*a44);
  a06=(-a06);
  a06=(a03?a06:0);
  a06=(a03?a06:0);
  a04=(a04+a06);
  a06=(a33*a22);
  a04=(a04+a06);
  a44=(a44*a20);
  a04=(a04-a44);
  a44=(a39*a15);
  a04=(a04+a44);
  a44=(a04/a37);
  a44=(-a44);
  if (res[1]!=0) res[1][6]=a44;
  a20=(a40*a22);
  a20=(a03?a20:0);
  a06=(a36*a39);
  a45=(a34*a33);
  a06=(a06+a45);
  a20=(a20-a06);
  a06=(a24*a15);
  a06=(a03?a06:0);
  a20=(a20+a06);
  a36=(a36*a33);
  a20=(a20+a36);
  a39=(a34*a39);
  a20=(a20+a39);
  a40=(a40*a15);
  a40=(-a40);
  a40=(a03?a40:0);
  a20=(a20+a40);
  a24=(a24*a22);
  a24=(-a24);
  a24=(a03?a24:0);
  a20=(a20+a24);
  a24=(a20/a37);
  if (res[1]!=0) res[1][7]=a24;
  a40=arg[0]? arg[0][14] : 0;
  a16=(a16*a40);
  a27=(a16+a27);
  a40=(a27/a37);
  a40=(-a40);
  if (res[1]!=0) res[1][8]=a40;
  a38=(a38+a16);
  a16=(a38/a37);
  if (res[1]!=0) res[1][9]=a16;
  if (res[1]!=0) res[1][10]=a44;
  if (res[1]!=0) res[1][11]=a24;
  a24=0.;
  if (res[1]!=0) res[1][12]=a24;
  if (res[1]!=0) res[1][13]=a24;
  if (res[1]!=0) res[1][14]=a24;
  if (res[1]!=0) res[1][15]=a24;
  a44=arg[0]? arg[0][19] : 0;
  a16=arg[5]? arg[5][0] : 0;
  a40=arg[0]? arg[0][18] : 0;
  a39=arg[0]? arg[0][15] : 0;
  a07=(a10-a07);
  a39=(a39-a07);
  a36=arg[0]? arg[0][16] : 0;
  a39=(a39-a36);
  a36=arg[0]? arg[0][17] : 0;
  a36=(a39-a36);
  a33=arg[3]? arg[3][0] : 0;
  a36=(a36*a33);
  a40=(a40?a36:0);
  a16=(a16+a40);
  a40=casadi_fmax(a24,a16);
  a44=(a44?a40:0);
  a40=arg[0]? arg[0][20] : 0;
  a40=(a40?a16:0);
  a44=(a44+a40);
  if (res[2]!=0) res[2][0]=a44;
  a40=-1.5707963267948966e+00;
  a02=(a02?a40:0);
  a05=acos(a05);
  a05=(-a05);
  a03=(a03?a05:0);
  a02=(a02+a03);
  if (res[3]!=0) res[3][0]=a02;
  a03=arg[0]? arg[0][21] : 0;
  if (res[4]!=0) res[4][0]=a03;
  a03=arg[0]? arg[0][22] : 0;
  if (res[4]!=0) res[4][1]=a03;
  if (res[4]!=0) res[4][2]=a11;
  if (res[4]!=0) res[4][3]=a12;
  if (res[5]!=0) res[5][0]=a39;
  if (res[6]!=0) res[6][0]=a24;
  a01=(a01+a00);
  if (res[6]!=0) res[6][1]=a01;
  a39=arg[0]? arg[0][23] : 0;
  if (res[6]!=0) res[6][2]=a39;
  a12=arg[0]? arg[0][24] : 0;
  a01=(a01-a12);
  a08=(a08+a01);
  if (res[6]!=0) res[6][3]=a08;
  a08=arg[0]? arg[0][26] : 0;
  a12=arg[0]? arg[0][25] : 0;
  a11=(a12-a10);
  a03=cos(a11);
  a03=(a14*a03);
  a03=(a08-a03);
  a05=cos(a07);
  a05=(a21*a05);
  a05=(a03+a05);
  if (res[6]!=0) res[6][4]=a05;
  a11=sin(a11);
  a11=(a14*a11);
  a11=(a01+a11);
  a07=sin(a07);
  a21=(a21*a07);
  a21=(a11+a21);
  if (res[6]!=0) res[6][5]=a21;
  if (res[6]!=0) res[6][6]=a03;
  if (res[6]!=0) res[6][7]=a11;
  if (res[6]!=0) res[6][8]=a08;
  if (res[6]!=0) res[6][9]=a01;
  a01=arg[0]? arg[0][27] : 0;
  if (res[7]!=0) res[7][0]=a01;
  a10=(a10+a12);
  a10=(-a10);
  if (res[7]!=0) res[7][1]=a10;
  if (res[8]!=0) res[8][0]=a24;
  if (res[8]!=0) res[8][1]=a17;
  a10=arg[0]? arg[0][28] : 0;
  if (res[8]!=0) res[8][2]=a10;
  if (res[8]!=0) res[8][3]=a24;
  if (res[8]!=0) res[8][4]=a24;
  if (res[8]!=0) res[8][5]=a17;
  a10=arg[0]? arg[0][29] : 0;
  if (res[8]!=0) res[8][6]=a10;
  if (res[8]!=0) res[8][7]=a24;
  a10=sin(a02);
  a12=(-a10);
  if (res[8]!=0) res[8][8]=a12;
  a02=cos(a02);
  if (res[8]!=0) res[8][9]=a02;
  if (res[8]!=0) res[8][10]=a24;
  a15=(a15-a22);
  a22=(a10*a00);
  a15=(a15+a22);
  a22=(a02*a15);
  a01=(a02*a00);
  a01=(a01+a34);
  a14=(a14*a35);
  a01=(a01-a14);
  a14=(a10*a01);
  a22=(a22-a14);
  if (res[8]!=0) res[8][11]=a22;
  if (res[8]!=0) res[8][12]=a30;
  if (res[8]!=0) res[8][13]=a24;
  a22=arg[0]? arg[0][30] : 0;
  if (res[8]!=0) res[8][14]=a22;
  if (res[8]!=0) res[8][15]=a24;
  if (res[8]!=0) res[8][16]=a30;
  if (res[8]!=0) res[8][17]=a24;
  a30=arg[0]? arg[0][31] : 0;
  if (res[8]!=0) res[8][18]=a30;
  if (res[8]!=0) res[8][19]=a24;
  a30=(-a02);
  if (res[8]!=0) res[8][20]=a30;
  if (res[8]!=0) res[8][21]=a12;
  if (res[8]!=0) res[8][22]=a24;
  a10=(a10*a15);
  a02=(a02*a01);
  a10=(a10+a02);
  a10=(-a10);
  if (res[8]!=0) res[8][23]=a10;
  if (res[9]!=0) res[9][0]=a24;
  a10=arg[0]? arg[0][32] : 0;
  if (res[9]!=0) res[9][1]=a10;
  a10=arg[0]? arg[0][33] : 0;
  a10=(a44-a10);
  a02=arg[0]? arg[0][34] : 0;
  a10=(a10-a02);
  if (res[9]!=0) res[9][2]=a10;
  a10=arg[0]? arg[0][35] : 0;
  a44=(a44+a10);
  a44=(a44+a29);
  a13=(a13-a44);
  if (res[9]!=0) res[9][3]=a13;
  if (res[10]!=0) res[10][0]=a24;
  a13=(-a09);
  if (res[10]!=0) res[10][1]=a13;
  a18=casadi_fabs(a18);
  a00=(a00*a18);
  a18=(a05-a00);
  if (res[11]!=0) res[11][0]=a18;
  a05=(a05-a39);
  a05=(a05-a00);
  if (res[11]!=0) res[11][1]=a05;
  a09=casadi_fabs(a09);
  a09=(a09<=a17);
  a09=(!a09);
  a00=2.;
  a09=(a09?a00:0);
  a00=64.;
  a05=(a24<=a05);
  a18=(a24<=a18);
  a18=(a18?a17:0);
  a05=(a05?a18:0);
  a05=(a17-a05);
  a00=(a00*a05);
  a09=(a09+a00);
  a00=128.;
  a24=(a37!=a24);
  a37=casadi_fabs(a37);
  a05=casadi_inf;
  a37=(a37<a05);
  a20=casadi_fabs(a20);
  a20=(a20<a05);
  a04=casadi_fabs(a04);
  a04=(a04<a05);
  a38=casadi_fabs(a38);
  a38=(a38<a05);
  a27=casadi_fabs(a27);
  a27=(a27<a05);
  a31=casadi_fabs(a31);
  a31=(a31<a05);
  a43=casadi_fabs(a43);
  a43=(a43<a05);
  a42=casadi_fabs(a42);
  a42=(a42<a05);
  a41=casadi_fabs(a41);
  a41=(a41<a05);
  a23=casadi_fabs(a23);
  a23=(a23<a05);
  a32=casadi_fabs(a32);
  a32=(a32<a05);
  a28=casadi_fabs(a28);
  a28=(a28<a05);
  a19=casadi_fabs(a19);
  a19=(a19<a05);
  a25=casadi_fabs(a25);
  a25=(a25<a05);
  a26=casadi_fabs(a26);
  a26=(a26<a05);
  a26=(a26?a17:0);
  a25=(a25?a26:0);
  a19=(a19?a25:0);
  a28=(a28?a19:0);
  a32=(a32?a28:0);
  a23=(a23?a32:0);
  a41=(a41?a23:0);
  a42=(a42?a41:0);
  a43=(a43?a42:0);
  a31=(a31?a43:0);
  a31=(a04?a31:0);
  a31=(a20?a31:0);
  a27=(a27?a31:0);
  a38=(a38?a27:0);
  a04=(a04?a38:0);
  a20=(a20?a04:0);
  a37=(a37?a20:0);
  a24=(a24?a37:0);
  a17=(a17-a24);
  a00=(a00*a17);
  a09=(a09+a00);
  a00=arg[0]? arg[0][36] : 0;
  a09=(a09+a00);
  if (res[12]!=0) res[12][0]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f52(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s50;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_C_bogie_forward:(c[37x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f53(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=37;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f53(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s51;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_C_bogie_forward:(c[37x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f54(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=37;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f54(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s52;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_bogie_forward_consts:(geom[7],loads[3],spring[2])->(c[37]) */
static int casadi_f55(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a08=cos(a07);
  a08=(a06*a08);
  a08=(a05-a08);
  a09=casadi_sq(a08);
  a10=sin(a07);
  a11=casadi_sq(a10);
  a12=casadi_sq(a06);
  a11=(a11*a12);
  a09=(a09+a11);
  a09=sqrt(a09);
  if (res[0]!=0) res[0][1]=a09;
  a10=(a10*a06);
  a10=atan2(a10,a08);
  if (res[0]!=0) res[0][2]=a10;
  a08=arg[0]? arg[0][4] : 0;
  a09=casadi_sq(a08);
  if (res[0]!=0) res[0][3]=a09;
  a09=(a01-a02);
  a11=cos(a09);
  a12=arg[1]? arg[1][1] : 0;
  a13=(a11*a12);
  a13=(a13*a00);
  a14=cos(a02);
  a15=(a14*a12);
  a15=(a15*a03);
  a13=(a13+a15);
  if (res[0]!=0) res[0][4]=a13;
  a13=arg[1]? arg[1][0] : 0;
  a15=3.;
  a16=(a15*a12);
  a16=(a13+a16);
  if (res[0]!=0) res[0][5]=a16;
  a16=(a11*a00);
  if (res[0]!=0) res[0][6]=a16;
  a17=arg[1]? arg[1][2] : 0;
  a18=(a13*a17);
  if (res[0]!=0) res[0][7]=a18;
  if (res[0]!=0) res[0][8]=a11;
  a14=(a14*a03);
  if (res[0]!=0) res[0][9]=a14;
  a11=(a14-a16);
  if (res[0]!=0) res[0][10]=a11;
  a11=(-a02);
  a18=sin(a11);
  a18=(a03*a18);
  a18=(a08+a18);
  if (res[0]!=0) res[0][11]=a18;
  a14=(a14*a08);
  if (res[0]!=0) res[0][12]=a14;
  a16=(a16*a08);
  if (res[0]!=0) res[0][13]=a16;
  a09=sin(a09);
  a09=(a00*a09);
  a09=(a08+a09);
  if (res[0]!=0) res[0][14]=a09;
  a09=-3.1415926535897931e+00;
  a16=(a07+a09);
  if (res[0]!=0) res[0][15]=a16;
  if (res[0]!=0) res[0][16]=a02;
  a09=(a07+a09);
  a16=sin(a01);
  a16=(a16*a00);
  a16=(-a16);
  a14=cos(a01);
  a14=(a00*a14);
  a14=(a03-a14);
  a16=atan2(a16,a14);
  a14=(a16-a01);
  a14=sin(a14);
  a14=(a00*a14);
  a18=cos(a07);
  a18=(a06*a18);
  a05=(a05-a18);
  a18=casadi_sq(a05);
  a19=sin(a07);
  a20=casadi_sq(a19);
  a21=casadi_sq(a06);
  a20=(a20*a21);
  a18=(a18+a20);
  a18=sqrt(a18);
  a14=(a14/a18);
  a14=asin(a14);
  a19=(a19*a06);
  a19=atan2(a19,a05);
  a14=(a14-a19);
  a09=(a09-a14);
  a09=(a09-a16);
  if (res[0]!=0) res[0][17]=a09;
  a16=arg[2]? arg[2][0] : 0;
  a14=0.;
  a19=(a16==a14);
  a19=(!a19);
  if (res[0]!=0) res[0][18]=a19;
  a19=arg[2]? arg[2][1] : 0;
  a19=(a14<a19);
  if (res[0]!=0) res[0][19]=a19;
  a19=(!a19);
  if (res[0]!=0) res[0][20]=a19;
  if (res[0]!=0) res[0][21]=a11;
  a19=(-a04);
  if (res[0]!=0) res[0][22]=a19;
  a19=cos(a02);
  a19=(a03*a19);
  a04=cos(a04);
  a04=(a00*a04);
  a04=(a19-a04);
  if (res[0]!=0) res[0][23]=a04;
  a04=sin(a02);
  a04=(a03*a04);
  if (res[0]!=0) res[0][24]=a04;
  a10=(a10+a07);
  if (res[0]!=0) res[0][25]=a10;
  if (res[0]!=0) res[0][26]=a19;
  a19=3.1415926535897931e+00;
  a19=(a19-a02);
  if (res[0]!=0) res[0][27]=a19;
  a19=cos(a02);
  a19=(a03*a19);
  a10=(-a19);
  if (res[0]!=0) res[0][28]=a10;
  a01=(a01-a02);
  a02=cos(a01);
  a02=(a00*a02);
  a10=(-a02);
  if (res[0]!=0) res[0][29]=a10;
  a11=sin(a11);
  a03=(a03*a11);
  a03=(a08+a03);
  a03=(-a03);
  if (res[0]!=0) res[0][30]=a03;
  a01=sin(a01);
  a00=(a00*a01);
  a08=(a08+a00);
  a08=(-a08);
  if (res[0]!=0) res[0][31]=a08;
  a15=(a15*a12);
  a15=(a13+a15);
  if (res[0]!=0) res[0][32]=a15;
  a02=(a02*a12);
  if (res[0]!=0) res[0][33]=a02;
  a19=(a19*a12);
  if (res[0]!=0) res[0][34]=a19;
  a13=(a13*a17);
  if (res[0]!=0) res[0][35]=a13;
  a13=256.;
  a17=1.;
  a16=(a16==a14);
  a14=(a16?a17:0);
  a16=(!a16);
  a09=casadi_fabs(a09);
  a19=casadi_inf;
  a09=(a09<a19);
  a09=(a09?a17:0);
  a16=(a16?a09:0);
  a14=(a14+a16);
  a17=(a17-a14);
  a13=(a13*a17);
  if (res[0]!=0) res[0][36]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f55(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s50;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_bogie_forward:(c[25],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f56(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[5]? arg[5][0] : 0;
  a01=(a01-a02);
  a03=arg[0]? arg[0][1] : 0;
  a01=(a01/a03);
  a03=casadi_fabs(a01);
  a04=1.;
  a03=(a03<=a04);
  a03=(!a03);
  a05=2.;
  a03=(a03?a05:0);
  a05=64.;
  a06=0.;
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[1]? arg[1][3] : 0;
  a09=arg[0]? arg[0][2] : 0;
  a01=asin(a01);
  a09=(a09-a01);
  a09=cos(a09);
  a09=(a08*a09);
  a07=(a07-a09);
  a09=arg[1]? arg[1][2] : 0;
  a10=arg[0]? arg[0][4] : 0;
  a11=(a01-a10);
  a12=cos(a11);
  a12=(a09*a12);
  a07=(a07+a12);
  a12=arg[0]? arg[0][5] : 0;
  a12=(a07-a12);
  a13=arg[1]? arg[1][4] : 0;
  a14=(a13<=a02);
  a15=(a14?a04:0);
  a14=(!a14);
  a02=(a13-a02);
  a16=casadi_sq(a02);
  a17=arg[0]? arg[0][6] : 0;
  a16=(a16/a17);
  a16=(a04-a16);
  a16=sqrt(a16);
  a16=(a14?a16:0);
  a15=(a15+a16);
  a16=casadi_fabs(a15);
  a16=(a13*a16);
  a12=(a12-a16);
  a12=(a06<=a12);
  a07=(a07-a16);
  a07=(a06<=a07);
  a07=(a07?a04:0);
  a12=(a12?a07:0);
  a12=(a04-a12);
  a05=(a05*a12);
  a03=(a03+a05);
  a05=128.;
  a10=(a10-a01);
  a01=-3.1415926535897931e+00;
  a10=(a10+a01);
  a01=arg[1]? arg[1][6] : 0;
  a01=(a10+a01);
  a12=cos(a01);
  a07=(a12*a08);
  a16=(a15*a13);
  a17=(a07-a16);
  a18=cos(a10);
  a18=(a09*a18);
  a17=(a17-a18);
  a19=(a15*a17);
  a20=(a02/a13);
  a21=(a14?a02:0);
  a10=(-a10);
  a10=sin(a10);
  a09=(a09*a10);
  a21=(a21+a09);
  a01=(-a01);
  a01=sin(a01);
  a01=(a01*a08);
  a21=(a21-a01);
  a10=(a20*a21);
  a10=(-a10);
  a10=(a14?a10:0);
  a19=(a19+a10);
  a10=(a04+a19);
  a22=arg[0]? arg[0][7] : 0;
  a17=(a20*a17);
  a17=(a14?a17:0);
  a21=(a15*a21);
  a17=(a17+a21);
  a17=(a20*a17);
  a21=(a22*a17);
  a21=(a14?a21:0);
  a23=arg[0]? arg[0][8] : 0;
  a24=(a15*a23);
  a21=(a21-a24);
  a10=(a10*a21);
  a21=(a15*a22);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a20*a25);
  a27=arg[1]? arg[1][1] : 0;
  a26=(a26*a27);
  a26=(a14?a26:0);
  a26=(a19+a26);
  a26=(a21*a26);
  a10=(a10+a26);
  a19=(a22*a19);
  a19=(a23+a19);
  a17=(a17*a19);
  a17=(-a17);
  a17=(a14?a17:0);
  a10=(a10+a17);
  a17=(a15*a25);
  a17=(a17*a27);
  a19=-1.;
  a26=(a20*a22);
  a28=(a14?a26:0);
  a19=(a19+a28);
  a17=(a17*a19);
  a10=(a10-a17);
  a17=(a10!=a06);
  a19=casadi_fabs(a10);
  a28=casadi_inf;
  a19=(a19<a28);
  a29=(a26*a18);
  a29=(a14?a29:0);
  a30=(a01*a24);
  a31=(a09*a21);
  a30=(a30+a31);
  a29=(a29-a30);
  a30=(a20*a23);
  a31=(a30*a07);
  a31=(a14?a31:0);
  a29=(a29+a31);
  a31=(a01*a21);
  a29=(a29+a31);
  a31=(a09*a24);
  a29=(a29+a31);
  a31=(a26*a07);
  a31=(-a31);
  a31=(a14?a31:0);
  a29=(a29+a31);
  a31=(a30*a18);
  a31=(-a31);
  a31=(a14?a31:0);
  a29=(a29+a31);
  a31=casadi_fabs(a29);
  a31=(a31<a28);
  a32=(a01*a30);
  a33=(a09*a26);
  a32=(a32+a33);
  a33=casadi_sq(a20);
  a34=arg[0]? arg[0][10] : 0;
  a35=(a33*a34);
  a35=(a14?a35:0);
  a32=(a32+a35);
  a32=(a14?a32:0);
  a35=casadi_sq(a15);
  a34=(a34*a35);
  a32=(a32+a34);
  a34=(a21*a07);
  a32=(a32-a34);
  a34=(a24*a18);
  a32=(a32-a34);
  a26=(a01*a26);
  a26=(-a26);
  a26=(a14?a26:0);
  a32=(a32+a26);
  a30=(a09*a30);
  a30=(-a30);
  a30=(a14?a30:0);
  a32=(a32+a30);
  a30=arg[0]? arg[0][11] : 0;
  a26=(a33*a30);
  a26=(-a26);
  a26=(a14?a26:0);
  a26=(a14?a26:0);
  a32=(a32+a26);
  a21=(a21*a18);
  a32=(a32+a21);
  a30=(a30*a35);
  a32=(a32-a30);
  a24=(a24*a07);
  a32=(a32+a24);
  a24=casadi_fabs(a32);
  a24=(a24<a28);
  a02=(a02*a35);
  a30=(a09*a33);
  a30=(a14?a30:0);
  a02=(a02+a30);
  a02=(a14?a02:0);
  a09=(a09*a35);
  a02=(a02+a09);
  a09=(a20*a33);
  a09=(a13*a09);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a02=(a02+a09);
  a09=(a01*a33);
  a09=(-a09);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a02=(a02+a09);
  a01=(a01*a35);
  a02=(a02-a01);
  a01=(a22*a02);
  a09=(a33*a07);
  a16=(a16*a33);
  a09=(a09-a16);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a16=(a35*a07);
  a09=(a09+a16);
  a16=(a15*a35);
  a13=(a13*a16);
  a09=(a09-a13);
  a13=(a33*a18);
  a13=(-a13);
  a13=(a14?a13:0);
  a13=(a14?a13:0);
  a09=(a09+a13);
  a13=(a35*a18);
  a09=(a09-a13);
  a13=arg[0]? arg[0][12] : 0;
  a13=(a09*a13);
  a16=(a01+a13);
  a30=casadi_fabs(a16);
  a30=(a30<a28);
  a02=(a23*a02);
  a13=(a13+a02);
  a21=casadi_fabs(a13);
  a21=(a21<a28);
  a26=arg[0]? arg[0][13] : 0;
  a26=(a09*a26);
  a01=(a01+a26);
  a34=casadi_fabs(a01);
  a34=(a34<a28);
  a26=(a26+a02);
  a02=casadi_fabs(a26);
  a02=(a02<a28);
  a36=arg[0]? arg[0][14] : 0;
  a37=(a15*a36);
  a38=casadi_fabs(a37);
  a38=(a38<a28);
  a39=(a36*a20);
  a40=(-a39);
  a40=(a14?a40:0);
  a40=casadi_fabs(a40);
  a40=(a40<a28);
  a33=(a14?a33:0);
  a33=(a14?a33:0);
  a33=(a33+a35);
  a35=(a22*a33);
  a41=(a09+a35);
  a42=casadi_fabs(a41);
  a42=(a42<a28);
  a43=(a33*a25);
  a43=(a27*a43);
  a43=(a09+a43);
  a44=casadi_fabs(a43);
  a44=(a44<a28);
  a45=arg[0]? arg[0][15] : 0;
  a46=arg[2]? arg[2][1] : 0;
  a18=(a18-a07);
  a46=(a46*a18);
  a45=(a45+a46);
  a46=arg[2]? arg[2][0] : 0;
  a12=(a12*a46);
  a12=(a12*a08);
  a45=(a45-a12);
  a12=(a37*a45);
  a08=casadi_fabs(a12);
  a08=(a08<a28);
  a46=(a20*a45);
  a46=(a46*a36);
  a46=(-a46);
  a46=(a14?a46:0);
  a36=casadi_fabs(a46);
  a36=(a36<a28);
  a18=arg[0]? arg[0][16] : 0;
  a18=(a09*a18);
  a22=(a18*a22);
  a07=arg[0]? arg[0][17] : 0;
  a09=(a09*a07);
  a22=(a22-a09);
  a35=(a35*a45);
  a22=(a22+a35);
  a35=casadi_fabs(a22);
  a35=(a35<a28);
  a23=(a23*a18);
  a09=(a09-a23);
  a25=(a25*a45);
  a25=(a25*a33);
  a25=(a25*a27);
  a09=(a09-a25);
  a25=casadi_fabs(a09);
  a25=(a25<a28);
  a25=(a25?a04:0);
  a35=(a35?a25:0);
  a36=(a36?a35:0);
  a08=(a08?a36:0);
  a44=(a44?a08:0);
  a42=(a42?a44:0);
  a40=(a40?a42:0);
  a38=(a38?a40:0);
  a02=(a02?a38:0);
  a34=(a34?a02:0);
  a34=(a24?a34:0);
  a34=(a31?a34:0);
  a21=(a21?a34:0);
  a30=(a30?a21:0);
  a24=(a24?a30:0);
  a31=(a31?a24:0);
  a19=(a19?a31:0);
  a17=(a17?a19:0);
  a04=(a04-a17);
  a05=(a05*a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][18] : 0;
  a03=(a03+a05);
  a05=(a03==a06);
  a05=(!a05);
  a04=casadi_nan;
  a05=(a05?a04:0);
  a04=(a00+a05);
  if (res[0]!=0) res[0][0]=a04;
  a17=arg[7]? arg[7][1] : 0;
  a19=(a17+a05);
  if (res[0]!=0) res[0][1]=a19;
  a31=(a29*a00);
  a24=arg[0]? arg[0][23] : 0;
  a30=arg[6]? arg[6][0] : 0;
  a21=arg[0]? arg[0][22] : 0;
  a34=arg[0]? arg[0][19] : 0;
  a34=(a34-a11);
  a11=arg[0]? arg[0][20] : 0;
  a34=(a34-a11);
  a11=arg[0]? arg[0][21] : 0;
  a34=(a34-a11);
  a11=arg[3]? arg[3][0] : 0;
  a34=(a34*a11);
  a21=(a21?a34:0);
  a30=(a30+a21);
  a21=casadi_fmax(a06,a30);
  a24=(a24?a21:0);
  a21=arg[0]? arg[0][24] : 0;
  a21=(a21?a30:0);
  a24=(a24+a21);
  a37=(a37*a24);
  a31=(a31-a37);
  a29=(a29*a17);
  a31=(a31+a29);
  a31=(a31-a12);
  a31=(a31/a10);
  a31=(a31+a05);
  if (res[0]!=0) res[0][2]=a31;
  a43=(a43*a24);
  a26=(a26*a00);
  a43=(a43+a26);
  a13=(a13*a17);
  a43=(a43+a13);
  a09=(a09-a43);
  a09=(a09/a10);
  a09=(a09+a05);
  if (res[1]!=0) res[1][0]=a09;
  a41=(a41*a24);
  a01=(a01*a00);
  a41=(a41+a01);
  a16=(a16*a17);
  a41=(a41+a16);
  a22=(a22+a41);
  a22=(a22/a10);
  a22=(a22+a05);
  if (res[1]!=0) res[1][1]=a22;
  a39=(a39*a24);
  a39=(-a39);
  a39=(a14?a39:0);
  a00=(a32*a00);
  a39=(a39-a00);
  a32=(a32*a17);
  a39=(a39-a32);
  a46=(a46+a39);
  a46=(a46/a10);
  a46=(a46+a05);
  a10=(a20*a46);
  a10=(a14?a10:0);
  a39=(a15*a31);
  a10=(a10+a39);
  if (res[1]!=0) res[1][2]=a10;
  a15=(a46*a15);
  a20=(a20*a31);
  a20=(-a20);
  a14=(a14?a20:0);
  a15=(a15+a14);
  if (res[2]!=0) res[2][0]=a15;
  if (res[3]!=0) res[3][0]=a24;
  a24=(a09<=a06);
  a24=(!a24);
  a15=arg[4]? arg[4][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a20=(a09*a14);
  a20=(a15+a20);
  a24=(a24?a20:0);
  a04=casadi_fabs(a04);
  a24=(a24-a04);
  if (res[4]!=0) res[4][0]=a24;
  if (res[4]!=0) res[4][1]=a09;
  a06=(a22<=a06);
  a06=(!a06);
  a04=(a22*a14);
  a15=(a15+a04);
  a06=(a06?a15:0);
  a19=casadi_fabs(a19);
  a06=(a06-a19);
  if (res[4]!=0) res[4][2]=a06;
  if (res[4]!=0) res[4][3]=a22;
  a14=(a46*a14);
  a31=casadi_fabs(a31);
  a14=(a14-a31);
  if (res[4]!=0) res[4][4]=a14;
  if (res[4]!=0) res[4][5]=a46;
  a24=casadi_fmin(a24,a09);
  a24=casadi_fmin(a24,a06);
  a24=casadi_fmin(a24,a22);
  a24=casadi_fmin(a24,a14);
  a24=casadi_fmin(a24,a46);
  a24=(a24+a05);
  if (res[5]!=0) res[5][0]=a24;
  if (res[6]!=0) res[6][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f56(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s53;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_C_bogie_forward:(c[25x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f57(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=25;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f57(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s54;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 47;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 47*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_C_bogie_forward:(c[25x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f58(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=25;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f58(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s55;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 47;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 47*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[25]) */
static int casadi_f59(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a08=cos(a07);
  a08=(a06*a08);
  a08=(a05-a08);
  a09=casadi_sq(a08);
  a10=sin(a07);
  a11=casadi_sq(a10);
  a12=casadi_sq(a06);
  a11=(a11*a12);
  a09=(a09+a11);
  a09=sqrt(a09);
  if (res[0]!=0) res[0][1]=a09;
  a10=(a10*a06);
  a10=atan2(a10,a08);
  a08=(a10+a07);
  if (res[0]!=0) res[0][2]=a08;
  a08=cos(a02);
  a08=(a03*a08);
  if (res[0]!=0) res[0][3]=a08;
  if (res[0]!=0) res[0][4]=a10;
  a04=cos(a04);
  a04=(a00*a04);
  a08=(a08-a04);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][4] : 0;
  a04=casadi_sq(a08);
  if (res[0]!=0) res[0][6]=a04;
  a04=cos(a02);
  a10=(a04*a03);
  if (res[0]!=0) res[0][7]=a10;
  a09=(a01-a02);
  a11=cos(a09);
  a12=(a11*a00);
  if (res[0]!=0) res[0][8]=a12;
  if (res[0]!=0) res[0][9]=a11;
  a13=(a10*a08);
  if (res[0]!=0) res[0][10]=a13;
  a13=(a12*a08);
  if (res[0]!=0) res[0][11]=a13;
  a09=sin(a09);
  a09=(a00*a09);
  a09=(a08+a09);
  if (res[0]!=0) res[0][12]=a09;
  a09=(-a02);
  a09=sin(a09);
  a09=(a03*a09);
  a08=(a08+a09);
  if (res[0]!=0) res[0][13]=a08;
  a10=(a10-a12);
  if (res[0]!=0) res[0][14]=a10;
  a10=arg[1]? arg[1][0] : 0;
  a12=arg[1]? arg[1][2] : 0;
  a12=(a10*a12);
  if (res[0]!=0) res[0][15]=a12;
  a12=3.;
  a08=arg[1]? arg[1][1] : 0;
  a12=(a12*a08);
  a10=(a10+a12);
  if (res[0]!=0) res[0][16]=a10;
  a11=(a11*a08);
  a11=(a11*a00);
  a04=(a04*a08);
  a04=(a04*a03);
  a11=(a11+a04);
  if (res[0]!=0) res[0][17]=a11;
  a11=256.;
  a04=1.;
  a08=arg[2]? arg[2][0] : 0;
  a10=0.;
  a12=(a08==a10);
  a09=(a12?a04:0);
  a12=(!a12);
  a13=-3.1415926535897931e+00;
  a14=(a07+a13);
  a15=sin(a01);
  a15=(a15*a00);
  a15=(-a15);
  a16=cos(a01);
  a16=(a00*a16);
  a03=(a03-a16);
  a15=atan2(a15,a03);
  a01=(a15-a01);
  a01=sin(a01);
  a00=(a00*a01);
  a01=cos(a07);
  a01=(a06*a01);
  a05=(a05-a01);
  a01=casadi_sq(a05);
  a03=sin(a07);
  a16=casadi_sq(a03);
  a17=casadi_sq(a06);
  a16=(a16*a17);
  a01=(a01+a16);
  a01=sqrt(a01);
  a00=(a00/a01);
  a00=asin(a00);
  a03=(a03*a06);
  a03=atan2(a03,a05);
  a00=(a00-a03);
  a14=(a14-a00);
  a14=(a14-a15);
  a15=casadi_fabs(a14);
  a00=casadi_inf;
  a15=(a15<a00);
  a15=(a15?a04:0);
  a12=(a12?a15:0);
  a09=(a09+a12);
  a04=(a04-a09);
  a11=(a11*a04);
  if (res[0]!=0) res[0][18]=a11;
  a07=(a07+a13);
  if (res[0]!=0) res[0][19]=a07;
  if (res[0]!=0) res[0][20]=a02;
  if (res[0]!=0) res[0][21]=a14;
  a08=(a08==a10);
  a08=(!a08);
  if (res[0]!=0) res[0][22]=a08;
  a08=arg[2]? arg[2][1] : 0;
  a10=(a10<a08);
  if (res[0]!=0) res[0][23]=a10;
  a10=(!a10);
  if (res[0]!=0) res[0][24]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f59(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s53;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_rocker_forward:(c[52],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f60(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a04=1.;
  a05=(a02?a04:0);
  a01=(a00-a01);
  a06=casadi_sq(a01);
  a07=arg[0]? arg[0][0] : 0;
  a06=(a06/a07);
  a06=(a04-a06);
  a06=sqrt(a06);
  a06=(a03?a06:0);
  a05=(a05+a06);
  a06=(a05*a00);
  a07=(a01/a00);
  a08=casadi_sq(a07);
  a09=(a06*a08);
  a10=arg[0]? arg[0][1] : 0;
  a11=(a08*a10);
  a09=(a09+a11);
  a09=(a03?a09:0);
  a09=(a03?a09:0);
  a11=casadi_sq(a05);
  a12=(a11*a10);
  a09=(a09+a12);
  a12=(a05*a11);
  a12=(a00*a12);
  a09=(a09+a12);
  a12=arg[0]? arg[0][2] : 0;
  a13=(a08*a12);
  a13=(-a13);
  a13=(a03?a13:0);
  a13=(a03?a13:0);
  a09=(a09+a13);
  a13=(a11*a12);
  a09=(a09-a13);
  a13=arg[0]? arg[0][3] : 0;
  a13=(a09*a13);
  a14=arg[0]? arg[0][5] : 0;
  a15=arg[0]? arg[0][4] : 0;
  a15=(a09*a15);
  a16=(a14*a15);
  a16=(a13-a16);
  a17=arg[0]? arg[0][6] : 0;
  a18=(a03?a08:0);
  a18=(a03?a18:0);
  a18=(a18+a11);
  a17=(a17*a18);
  a19=arg[1]? arg[1][1] : 0;
  a17=(a17*a19);
  a16=(a16-a17);
  a17=(a03?a01:0);
  a20=arg[0]? arg[0][7] : 0;
  a17=(a17+a20);
  a21=arg[0]? arg[0][8] : 0;
  a17=(a17-a21);
  a21=(a07*a17);
  a21=(-a21);
  a21=(a03?a21:0);
  a06=(a06+a10);
  a06=(a06-a12);
  a22=(a05*a06);
  a21=(a21-a22);
  a22=(a04+a21);
  a23=(a05*a14);
  a24=arg[0]? arg[0][9] : 0;
  a06=(a07*a06);
  a06=(a03?a06:0);
  a17=(a05*a17);
  a06=(a06-a17);
  a06=(a07*a06);
  a17=(a24*a06);
  a17=(a03?a17:0);
  a17=(a23+a17);
  a22=(a22*a17);
  a17=(a05*a24);
  a25=arg[0]? arg[0][10] : 0;
  a26=(a07*a25);
  a26=(a26*a19);
  a26=(a03?a26:0);
  a26=(a21+a26);
  a26=(a17*a26);
  a22=(a22-a26);
  a21=(a24*a21);
  a21=(a14+a21);
  a06=(a06*a21);
  a06=(-a06);
  a06=(a03?a06:0);
  a22=(a22+a06);
  a06=(a05*a25);
  a06=(a06*a19);
  a21=-1.;
  a26=(a07*a24);
  a27=(a03?a26:0);
  a21=(a21+a27);
  a06=(a06*a21);
  a22=(a22+a06);
  a06=(a16/a22);
  if (res[0]!=0) res[0][0]=a06;
  a15=(a15*a24);
  a15=(a15-a13);
  a13=(a24*a18);
  a06=arg[0]? arg[0][11] : 0;
  a21=(a13*a06);
  a15=(a15+a21);
  a21=(a15/a22);
  if (res[0]!=0) res[0][1]=a21;
  a21=(a07*a06);
  a27=arg[0]? arg[0][12] : 0;
  a21=(a21*a27);
  a21=(-a21);
  a21=(a03?a21:0);
  a28=(a21/a22);
  if (res[0]!=0) res[0][2]=a28;
  a05=(a05*a27);
  a06=(a05*a06);
  a28=(a06/a22);
  a28=(-a28);
  if (res[0]!=0) res[0][3]=a28;
  a18=(a18*a25);
  a19=(a19*a18);
  a19=(a09+a19);
  a18=(a19/a22);
  a18=(-a18);
  if (res[1]!=0) res[1][0]=a18;
  a13=(a09+a13);
  a18=(a13/a22);
  if (res[1]!=0) res[1][1]=a18;
  a27=(a27*a07);
  a27=(-a27);
  a27=(a03?a27:0);
  a18=(a27/a22);
  if (res[1]!=0) res[1][2]=a18;
  a18=(a05/a22);
  a18=(-a18);
  if (res[1]!=0) res[1][3]=a18;
  a18=arg[0]? arg[0][13] : 0;
  a18=(a09*a18);
  a01=(a01*a11);
  a25=(a20*a08);
  a25=(a03?a25:0);
  a01=(a01+a25);
  a01=(a03?a01:0);
  a25=(a20*a11);
  a01=(a01+a25);
  a25=(a07*a08);
  a25=(a00*a25);
  a25=(a03?a25:0);
  a25=(a03?a25:0);
  a25=(a03?a25:0);
  a01=(a01+a25);
  a25=arg[0]? arg[0][14] : 0;
  a28=(a25*a08);
  a28=(-a28);
  a28=(a03?a28:0);
  a28=(a03?a28:0);
  a01=(a01+a28);
  a28=(a25*a11);
  a01=(a01-a28);
  a28=(a14*a01);
  a29=(a18+a28);
  a30=(a29/a22);
  if (res[1]!=0) res[1][4]=a30;
  a24=(a24*a01);
  a18=(a18+a24);
  a01=(a18/a22);
  a01=(-a01);
  if (res[1]!=0) res[1][5]=a01;
  a14=(a07*a14);
  a01=(a25*a14);
  a30=(a20*a26);
  a01=(a01+a30);
  a30=arg[0]? arg[0][15] : 0;
  a31=(a08*a30);
  a31=(a03?a31:0);
  a01=(a01+a31);
  a01=(a03?a01:0);
  a30=(a30*a11);
  a01=(a01+a30);
  a30=(a17*a10);
  a01=(a01+a30);
  a30=(a23*a12);
  a01=(a01+a30);
  a30=(a25*a26);
  a30=(-a30);
  a30=(a03?a30:0);
  a01=(a01+a30);
  a30=(a20*a14);
  a30=(-a30);
  a30=(a03?a30:0);
  a01=(a01+a30);
  a30=arg[0]? arg[0][16] : 0;
  a08=(a08*a30);
  a08=(-a08);
  a08=(a03?a08:0);
  a08=(a03?a08:0);
  a01=(a01+a08);
  a08=(a17*a12);
  a01=(a01-a08);
  a30=(a30*a11);
  a01=(a01-a30);
  a30=(a23*a10);
  a01=(a01-a30);
  a30=(a01/a22);
  if (res[1]!=0) res[1][6]=a30;
  a11=(a25*a23);
  a08=(a20*a17);
  a11=(a11+a08);
  a08=(a26*a12);
  a08=(a03?a08:0);
  a11=(a11+a08);
  a08=(a14*a10);
  a08=(a03?a08:0);
  a11=(a11+a08);
  a25=(a25*a17);
  a11=(a11-a25);
  a20=(a20*a23);
  a11=(a11-a20);
  a26=(a26*a10);
  a26=(-a26);
  a26=(a03?a26:0);
  a11=(a11+a26);
  a14=(a14*a12);
  a14=(-a14);
  a14=(a03?a14:0);
  a11=(a11+a14);
  a14=(a11/a22);
  if (res[1]!=0) res[1][7]=a14;
  a12=arg[0]? arg[0][17] : 0;
  a09=(a09*a12);
  a28=(a09+a28);
  a12=(a28/a22);
  if (res[1]!=0) res[1][8]=a12;
  a09=(a09+a24);
  a24=(a09/a22);
  a24=(-a24);
  if (res[1]!=0) res[1][9]=a24;
  if (res[1]!=0) res[1][10]=a30;
  if (res[1]!=0) res[1][11]=a14;
  a14=0.;
  if (res[1]!=0) res[1][12]=a14;
  if (res[1]!=0) res[1][13]=a14;
  if (res[1]!=0) res[1][14]=a14;
  if (res[1]!=0) res[1][15]=a14;
  a30=arg[0]? arg[0][19] : 0;
  a24=arg[5]? arg[5][0] : 0;
  a12=arg[0]? arg[0][18] : 0;
  a24=(a24+a12);
  a12=casadi_fmax(a14,a24);
  a30=(a30?a12:0);
  a12=arg[0]? arg[0][20] : 0;
  a12=(a12?a24:0);
  a30=(a30+a12);
  if (res[2]!=0) res[2][0]=a30;
  a12=-1.5707963267948966e+00;
  a02=(a02?a12:0);
  a07=acos(a07);
  a07=(-a07);
  a03=(a03?a07:0);
  a02=(a02+a03);
  a03=(-a02);
  if (res[3]!=0) res[3][0]=a03;
  a07=arg[0]? arg[0][21] : 0;
  if (res[4]!=0) res[4][0]=a07;
  a07=arg[0]? arg[0][22] : 0;
  if (res[4]!=0) res[4][1]=a07;
  a07=arg[0]? arg[0][23] : 0;
  if (res[4]!=0) res[4][2]=a07;
  a07=arg[0]? arg[0][24] : 0;
  if (res[4]!=0) res[4][3]=a07;
  a07=arg[0]? arg[0][25] : 0;
  if (res[5]!=0) res[5][0]=a07;
  if (res[6]!=0) res[6][0]=a14;
  if (res[6]!=0) res[6][1]=a00;
  a07=arg[0]? arg[0][26] : 0;
  if (res[6]!=0) res[6][2]=a07;
  a07=arg[0]? arg[0][27] : 0;
  if (res[6]!=0) res[6][3]=a07;
  a07=arg[0]? arg[0][28] : 0;
  if (res[6]!=0) res[6][4]=a07;
  a07=arg[0]? arg[0][29] : 0;
  if (res[6]!=0) res[6][5]=a07;
  a07=arg[0]? arg[0][30] : 0;
  if (res[6]!=0) res[6][6]=a07;
  a07=arg[0]? arg[0][31] : 0;
  if (res[6]!=0) res[6][7]=a07;
  a07=arg[0]? arg[0][32] : 0;
  if (res[6]!=0) res[6][8]=a07;
  a07=arg[0]? arg[0][33] : 0;
  if (res[6]!=0) res[6][9]=a07;
  a07=arg[0]? arg[0][34] : 0;
  if (res[7]!=0) res[7][0]=a07;
  a07=arg[0]? arg[0][35] : 0;
  if (res[7]!=0) res[7][1]=a07;
  if (res[8]!=0) res[8][0]=a14;
  if (res[8]!=0) res[8][1]=a04;
  a07=arg[0]? arg[0][36] : 0;
  if (res[8]!=0) res[8][2]=a07;
  if (res[8]!=0) res[8][3]=a14;
  if (res[8]!=0) res[8][4]=a14;
  if (res[8]!=0) res[8][5]=a04;
  a07=arg[0]? arg[0][37] : 0;
  if (res[8]!=0) res[8][6]=a07;
  if (res[8]!=0) res[8][7]=a14;
  a03=sin(a03);
  a07=(-a03);
  if (res[8]!=0) res[8][8]=a07;
  a02=cos(a02);
  if (res[8]!=0) res[8][9]=a02;
  if (res[8]!=0) res[8][10]=a14;
  a07=arg[0]? arg[0][38] : 0;
  a12=(a03*a00);
  a07=(a07+a12);
  a12=(a02*a07);
  a00=(a02*a00);
  a24=arg[0]? arg[0][39] : 0;
  a00=(a00+a24);
  a24=arg[0]? arg[0][40] : 0;
  a00=(a00-a24);
  a24=(a03*a00);
  a12=(a12-a24);
  if (res[8]!=0) res[8][11]=a12;
  if (res[8]!=0) res[8][12]=a04;
  if (res[8]!=0) res[8][13]=a14;
  a12=arg[0]? arg[0][41] : 0;
  if (res[8]!=0) res[8][14]=a12;
  if (res[8]!=0) res[8][15]=a14;
  if (res[8]!=0) res[8][16]=a04;
  if (res[8]!=0) res[8][17]=a14;
  a12=arg[0]? arg[0][42] : 0;
  if (res[8]!=0) res[8][18]=a12;
  if (res[8]!=0) res[8][19]=a14;
  if (res[8]!=0) res[8][20]=a02;
  if (res[8]!=0) res[8][21]=a03;
  if (res[8]!=0) res[8][22]=a14;
  a03=(a03*a07);
  a02=(a02*a00);
  a03=(a03+a02);
  if (res[8]!=0) res[8][23]=a03;
  if (res[9]!=0) res[9][0]=a14;
  a03=arg[0]? arg[0][43] : 0;
  if (res[9]!=0) res[9][1]=a03;
  a03=arg[0]? arg[0][44] : 0;
  a03=(a30-a03);
  a02=arg[0]? arg[0][45] : 0;
  a03=(a03-a02);
  if (res[9]!=0) res[9][2]=a03;
  a03=arg[0]? arg[0][48] : 0;
  a02=arg[0]? arg[0][46] : 0;
  a30=(a30+a02);
  a02=arg[0]? arg[0][47] : 0;
  a30=(a30+a02);
  a03=(a03-a30);
  if (res[9]!=0) res[9][3]=a03;
  if (res[10]!=0) res[10][0]=a14;
  a03=arg[0]? arg[0][49] : 0;
  if (res[10]!=0) res[10][1]=a03;
  if (res[11]!=0) res[11][0]=a04;
  if (res[11]!=0) res[11][1]=a04;
  a03=arg[0]? arg[0][50] : 0;
  a30=128.;
  a14=(a22!=a14);
  a22=casadi_fabs(a22);
  a02=casadi_inf;
  a22=(a22<a02);
  a11=casadi_fabs(a11);
  a11=(a11<a02);
  a01=casadi_fabs(a01);
  a01=(a01<a02);
  a09=casadi_fabs(a09);
  a09=(a09<a02);
  a28=casadi_fabs(a28);
  a28=(a28<a02);
  a18=casadi_fabs(a18);
  a18=(a18<a02);
  a29=casadi_fabs(a29);
  a29=(a29<a02);
  a05=casadi_fabs(a05);
  a05=(a05<a02);
  a27=casadi_fabs(a27);
  a27=(a27<a02);
  a13=casadi_fabs(a13);
  a13=(a13<a02);
  a19=casadi_fabs(a19);
  a19=(a19<a02);
  a06=casadi_fabs(a06);
  a06=(a06<a02);
  a21=casadi_fabs(a21);
  a21=(a21<a02);
  a15=casadi_fabs(a15);
  a15=(a15<a02);
  a16=casadi_fabs(a16);
  a16=(a16<a02);
  a16=(a16?a04:0);
  a15=(a15?a16:0);
  a21=(a21?a15:0);
  a06=(a06?a21:0);
  a19=(a19?a06:0);
  a13=(a13?a19:0);
  a27=(a27?a13:0);
  a05=(a05?a27:0);
  a29=(a29?a05:0);
  a18=(a18?a29:0);
  a18=(a01?a18:0);
  a18=(a11?a18:0);
  a28=(a28?a18:0);
  a09=(a09?a28:0);
  a01=(a01?a09:0);
  a11=(a11?a01:0);
  a22=(a22?a11:0);
  a14=(a14?a22:0);
  a04=(a04-a14);
  a30=(a30*a04);
  a03=(a03+a30);
  a30=arg[0]? arg[0][51] : 0;
  a03=(a03+a30);
  if (res[12]!=0) res[12][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f60(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_C_rocker_forward:(c[52x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f61(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=52;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f61(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s57;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 32;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 32*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_C_rocker_forward:(c[52x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f62(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=52;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f62(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s58;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 32;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 32*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_rocker_forward_consts:(geom[7],loads[3],spring[2])->(c[52]) */
static int casadi_f63(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a01);
  a06=(a03*a06);
  a06=(a05-a06);
  a04=atan2(a04,a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][5] : 0;
  a09=sin(a08);
  a09=(a09*a07);
  a09=(-a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=cos(a08);
  a11=(a07*a11);
  a11=(a10-a11);
  a09=atan2(a09,a11);
  a11=(a09-a08);
  a12=sin(a11);
  a12=(a07*a12);
  a06=casadi_sq(a06);
  a02=casadi_sq(a02);
  a13=casadi_sq(a03);
  a02=(a02*a13);
  a06=(a06+a02);
  a06=sqrt(a06);
  a06=(a12/a06);
  a02=asin(a06);
  a13=(a04-a02);
  a14=-3.1415926535897931e+00;
  a13=(a13+a14);
  a15=(a13+a01);
  a16=cos(a15);
  a17=(a16*a03);
  if (res[0]!=0) res[0][1]=a17;
  a18=cos(a13);
  a18=(a05*a18);
  if (res[0]!=0) res[0][2]=a18;
  a19=(a08-a09);
  a20=cos(a19);
  a21=arg[1]? arg[1][1] : 0;
  a22=(a20*a21);
  a22=(a22*a07);
  a23=cos(a09);
  a24=(a23*a21);
  a24=(a24*a10);
  a22=(a22+a24);
  if (res[0]!=0) res[0][3]=a22;
  a22=arg[1]? arg[1][0] : 0;
  a24=3.;
  a25=(a24*a21);
  a25=(a22+a25);
  if (res[0]!=0) res[0][4]=a25;
  a25=(a20*a07);
  if (res[0]!=0) res[0][5]=a25;
  a26=arg[1]? arg[1][2] : 0;
  a27=(a22*a26);
  a18=(a18-a17);
  a18=(a21*a18);
  a27=(a27+a18);
  a16=(a16*a22);
  a16=(a16*a03);
  a27=(a27-a16);
  a16=(a20*a27);
  if (res[0]!=0) res[0][6]=a16;
  a16=(-a13);
  a16=sin(a16);
  a16=(a05*a16);
  if (res[0]!=0) res[0][7]=a16;
  a16=(-a15);
  a18=sin(a16);
  a17=(a18*a03);
  if (res[0]!=0) res[0][8]=a17;
  a23=(a23*a10);
  if (res[0]!=0) res[0][9]=a23;
  if (res[0]!=0) res[0][10]=a20;
  if (res[0]!=0) res[0][11]=a27;
  a27=(a23-a25);
  if (res[0]!=0) res[0][12]=a27;
  a27=(-a09);
  a20=sin(a27);
  a20=(a10*a20);
  a20=(a00+a20);
  if (res[0]!=0) res[0][13]=a20;
  a18=(a18*a03);
  if (res[0]!=0) res[0][14]=a18;
  a23=(a23*a00);
  if (res[0]!=0) res[0][15]=a23;
  a25=(a25*a00);
  if (res[0]!=0) res[0][16]=a25;
  a19=sin(a19);
  a19=(a07*a19);
  a19=(a00+a19);
  if (res[0]!=0) res[0][17]=a19;
  a19=arg[2]? arg[2][0] : 0;
  a25=0.;
  a23=(a19==a25);
  a23=(!a23);
  a18=(a01+a14);
  a20=asin(a06);
  a17=(a20-a04);
  a18=(a18-a17);
  a18=(a18-a09);
  a14=(a01+a14);
  a28=sin(a08);
  a28=(a28*a07);
  a28=(-a28);
  a29=cos(a08);
  a29=(a07*a29);
  a29=(a10-a29);
  a28=atan2(a28,a29);
  a29=(a28-a08);
  a29=sin(a29);
  a29=(a07*a29);
  a30=cos(a01);
  a30=(a03*a30);
  a30=(a05-a30);
  a31=casadi_sq(a30);
  a32=sin(a01);
  a33=casadi_sq(a32);
  a34=casadi_sq(a03);
  a33=(a33*a34);
  a31=(a31+a33);
  a31=sqrt(a31);
  a29=(a29/a31);
  a29=asin(a29);
  a32=(a32*a03);
  a32=atan2(a32,a30);
  a29=(a29-a32);
  a14=(a14-a29);
  a14=(a14-a28);
  a28=(a18-a14);
  a28=(a28*a19);
  a23=(a23?a28:0);
  if (res[0]!=0) res[0][18]=a23;
  a23=arg[2]? arg[2][1] : 0;
  a23=(a25<a23);
  if (res[0]!=0) res[0][19]=a23;
  a23=(!a23);
  if (res[0]!=0) res[0][20]=a23;
  if (res[0]!=0) res[0][21]=a27;
  a23=(-a11);
  if (res[0]!=0) res[0][22]=a23;
  a23=(-a13);
  if (res[0]!=0) res[0][23]=a23;
  if (res[0]!=0) res[0][24]=a16;
  if (res[0]!=0) res[0][25]=a18;
  a18=cos(a09);
  a18=(a10*a18);
  a11=cos(a11);
  a11=(a07*a11);
  a11=(a18-a11);
  if (res[0]!=0) res[0][26]=a11;
  a11=sin(a09);
  a11=(a10*a11);
  a11=(a00-a11);
  a12=(a12+a11);
  if (res[0]!=0) res[0][27]=a12;
  a04=(a04+a01);
  a20=(a04-a20);
  a01=cos(a20);
  a01=(a03*a01);
  a01=(a18-a01);
  a12=cos(a17);
  a12=(a05*a12);
  a12=(a01+a12);
  if (res[0]!=0) res[0][28]=a12;
  a20=sin(a20);
  a20=(a03*a20);
  a20=(a11+a20);
  a17=sin(a17);
  a17=(a05*a17);
  a17=(a20+a17);
  if (res[0]!=0) res[0][29]=a17;
  if (res[0]!=0) res[0][30]=a01;
  if (res[0]!=0) res[0][31]=a20;
  if (res[0]!=0) res[0][32]=a18;
  if (res[0]!=0) res[0][33]=a11;
  a11=3.1415926535897931e+00;
  a11=(a11-a09);
  if (res[0]!=0) res[0][34]=a11;
  a02=(a02+a04);
  a02=(-a02);
  if (res[0]!=0) res[0][35]=a02;
  a02=cos(a09);
  a02=(a10*a02);
  a04=(-a02);
  if (res[0]!=0) res[0][36]=a04;
  a08=(a08-a09);
  a09=cos(a08);
  a09=(a07*a09);
  a04=(-a09);
  if (res[0]!=0) res[0][37]=a04;
  a15=cos(a15);
  a04=(a15*a03);
  a11=cos(a13);
  a11=(a05*a11);
  a18=(a04-a11);
  if (res[0]!=0) res[0][38]=a18;
  a13=(-a13);
  a13=sin(a13);
  a05=(a05*a13);
  if (res[0]!=0) res[0][39]=a05;
  a16=sin(a16);
  a16=(a03*a16);
  if (res[0]!=0) res[0][40]=a16;
  a27=sin(a27);
  a10=(a10*a27);
  a10=(a00+a10);
  if (res[0]!=0) res[0][41]=a10;
  a08=sin(a08);
  a07=(a07*a08);
  a00=(a00+a07);
  if (res[0]!=0) res[0][42]=a00;
  a24=(a24*a21);
  a24=(a22+a24);
  if (res[0]!=0) res[0][43]=a24;
  a09=(a09*a21);
  if (res[0]!=0) res[0][44]=a09;
  a02=(a02*a21);
  if (res[0]!=0) res[0][45]=a02;
  a26=(a22*a26);
  if (res[0]!=0) res[0][46]=a26;
  a11=(a11-a04);
  a21=(a21*a11);
  if (res[0]!=0) res[0][47]=a21;
  a15=(a15*a22);
  a15=(a15*a03);
  if (res[0]!=0) res[0][48]=a15;
  a15=(-a06);
  if (res[0]!=0) res[0][49]=a15;
  a06=casadi_fabs(a06);
  a15=1.;
  a06=(a06<=a15);
  a06=(!a06);
  a03=2.;
  a06=(a06?a03:0);
  if (res[0]!=0) res[0][50]=a06;
  a06=256.;
  a19=(a19==a25);
  a25=(a19?a15:0);
  a19=(!a19);
  a14=casadi_fabs(a14);
  a03=casadi_inf;
  a14=(a14<a03);
  a14=(a14?a15:0);
  a19=(a19?a14:0);
  a25=(a25+a19);
  a15=(a15-a25);
  a06=(a06*a15);
  if (res[0]!=0) res[0][51]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f63(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_rocker_forward:(c[23],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f64(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[0]? arg[0][18] : 0;
  a02=128.;
  a03=1.;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[5]? arg[5][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a05=(a04-a05);
  a08=(a05/a04);
  a09=(a07?a05:0);
  a10=arg[0]? arg[0][0] : 0;
  a09=(a09+a10);
  a11=arg[0]? arg[0][1] : 0;
  a09=(a09-a11);
  a11=(a08*a09);
  a11=(-a11);
  a11=(a07?a11:0);
  a06=(a06?a03:0);
  a12=casadi_sq(a05);
  a13=arg[0]? arg[0][2] : 0;
  a12=(a12/a13);
  a12=(a03-a12);
  a12=sqrt(a12);
  a12=(a07?a12:0);
  a06=(a06+a12);
  a12=(a06*a04);
  a13=arg[0]? arg[0][3] : 0;
  a14=(a12+a13);
  a15=arg[0]? arg[0][4] : 0;
  a14=(a14-a15);
  a16=(a06*a14);
  a11=(a11-a16);
  a16=(a03+a11);
  a17=arg[0]? arg[0][5] : 0;
  a18=(a06*a17);
  a19=arg[0]? arg[0][6] : 0;
  a14=(a08*a14);
  a14=(a07?a14:0);
  a09=(a06*a09);
  a14=(a14-a09);
  a14=(a08*a14);
  a09=(a19*a14);
  a09=(a07?a09:0);
  a09=(a18+a09);
  a16=(a16*a09);
  a09=(a06*a19);
  a20=arg[0]? arg[0][7] : 0;
  a21=(a08*a20);
  a22=arg[1]? arg[1][1] : 0;
  a21=(a21*a22);
  a21=(a07?a21:0);
  a21=(a11+a21);
  a21=(a09*a21);
  a16=(a16-a21);
  a11=(a19*a11);
  a11=(a17+a11);
  a14=(a14*a11);
  a14=(-a14);
  a14=(a07?a14:0);
  a16=(a16+a14);
  a14=(a06*a20);
  a14=(a14*a22);
  a11=-1.;
  a21=(a08*a19);
  a23=(a07?a21:0);
  a11=(a11+a23);
  a14=(a14*a11);
  a16=(a16+a14);
  a14=0.;
  a11=(a16!=a14);
  a23=casadi_fabs(a16);
  a24=casadi_inf;
  a23=(a23<a24);
  a25=arg[0]? arg[0][8] : 0;
  a26=(a25*a18);
  a27=(a10*a09);
  a26=(a26+a27);
  a27=(a21*a15);
  a27=(a07?a27:0);
  a26=(a26+a27);
  a27=(a08*a17);
  a28=(a27*a13);
  a28=(a07?a28:0);
  a26=(a26+a28);
  a28=(a25*a09);
  a26=(a26-a28);
  a28=(a10*a18);
  a26=(a26-a28);
  a28=(a21*a13);
  a28=(-a28);
  a28=(a07?a28:0);
  a26=(a26+a28);
  a28=(a27*a15);
  a28=(-a28);
  a28=(a07?a28:0);
  a26=(a26+a28);
  a28=casadi_fabs(a26);
  a28=(a28<a24);
  a29=(a25*a27);
  a30=(a10*a21);
  a29=(a29+a30);
  a30=casadi_sq(a08);
  a31=arg[0]? arg[0][9] : 0;
  a32=(a30*a31);
  a32=(a07?a32:0);
  a29=(a29+a32);
  a29=(a07?a29:0);
  a32=casadi_sq(a06);
  a31=(a31*a32);
  a29=(a29+a31);
  a31=(a09*a13);
  a29=(a29+a31);
  a31=(a18*a15);
  a29=(a29+a31);
  a21=(a25*a21);
  a21=(-a21);
  a21=(a07?a21:0);
  a29=(a29+a21);
  a27=(a10*a27);
  a27=(-a27);
  a27=(a07?a27:0);
  a29=(a29+a27);
  a27=arg[0]? arg[0][10] : 0;
  a21=(a30*a27);
  a21=(-a21);
  a21=(a07?a21:0);
  a21=(a07?a21:0);
  a29=(a29+a21);
  a09=(a09*a15);
  a29=(a29-a09);
  a27=(a27*a32);
  a29=(a29-a27);
  a18=(a18*a13);
  a29=(a29-a18);
  a18=casadi_fabs(a29);
  a18=(a18<a24);
  a12=(a12*a30);
  a27=(a30*a13);
  a12=(a12+a27);
  a12=(a07?a12:0);
  a12=(a07?a12:0);
  a13=(a32*a13);
  a12=(a12+a13);
  a13=(a06*a32);
  a13=(a04*a13);
  a12=(a12+a13);
  a13=(a30*a15);
  a13=(-a13);
  a13=(a07?a13:0);
  a13=(a07?a13:0);
  a12=(a12+a13);
  a15=(a32*a15);
  a12=(a12-a15);
  a15=arg[0]? arg[0][11] : 0;
  a15=(a12*a15);
  a05=(a05*a32);
  a13=(a10*a30);
  a13=(a07?a13:0);
  a05=(a05+a13);
  a05=(a07?a05:0);
  a10=(a10*a32);
  a05=(a05+a10);
  a10=(a08*a30);
  a04=(a04*a10);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a05=(a05+a04);
  a04=(a25*a30);
  a04=(-a04);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a05=(a05+a04);
  a25=(a25*a32);
  a05=(a05-a25);
  a25=(a19*a05);
  a04=(a15+a25);
  a10=casadi_fabs(a04);
  a10=(a10<a24);
  a05=(a17*a05);
  a15=(a15+a05);
  a13=casadi_fabs(a15);
  a13=(a13<a24);
  a27=arg[0]? arg[0][12] : 0;
  a27=(a12*a27);
  a25=(a27+a25);
  a09=casadi_fabs(a25);
  a09=(a09<a24);
  a27=(a27+a05);
  a05=casadi_fabs(a27);
  a05=(a05<a24);
  a21=arg[0]? arg[0][13] : 0;
  a31=(a06*a21);
  a33=casadi_fabs(a31);
  a33=(a33<a24);
  a34=(a21*a08);
  a35=(-a34);
  a35=(a07?a35:0);
  a35=casadi_fabs(a35);
  a35=(a35<a24);
  a30=(a07?a30:0);
  a30=(a07?a30:0);
  a30=(a30+a32);
  a32=(a19*a30);
  a36=(a12+a32);
  a37=casadi_fabs(a36);
  a37=(a37<a24);
  a20=(a30*a20);
  a20=(a22*a20);
  a20=(a12+a20);
  a38=casadi_fabs(a20);
  a38=(a38<a24);
  a39=arg[0]? arg[0][14] : 0;
  a40=(a31*a39);
  a41=casadi_fabs(a40);
  a41=(a41<a24);
  a42=(a08*a39);
  a42=(a42*a21);
  a42=(-a42);
  a42=(a07?a42:0);
  a21=casadi_fabs(a42);
  a21=(a21<a24);
  a43=arg[0]? arg[0][15] : 0;
  a43=(a12*a43);
  a19=(a43*a19);
  a44=arg[0]? arg[0][16] : 0;
  a12=(a12*a44);
  a19=(a19-a12);
  a32=(a32*a39);
  a19=(a19+a32);
  a32=casadi_fabs(a19);
  a32=(a32<a24);
  a17=(a17*a43);
  a12=(a12-a17);
  a17=arg[0]? arg[0][17] : 0;
  a17=(a17*a30);
  a17=(a17*a22);
  a12=(a12-a17);
  a17=casadi_fabs(a12);
  a17=(a17<a24);
  a17=(a17?a03:0);
  a32=(a32?a17:0);
  a21=(a21?a32:0);
  a41=(a41?a21:0);
  a38=(a38?a41:0);
  a37=(a37?a38:0);
  a35=(a35?a37:0);
  a33=(a33?a35:0);
  a05=(a05?a33:0);
  a09=(a09?a05:0);
  a09=(a18?a09:0);
  a09=(a28?a09:0);
  a13=(a13?a09:0);
  a10=(a10?a13:0);
  a18=(a18?a10:0);
  a28=(a28?a18:0);
  a23=(a23?a28:0);
  a11=(a11?a23:0);
  a03=(a03-a11);
  a02=(a02*a03);
  a01=(a01+a02);
  a02=arg[0]? arg[0][19] : 0;
  a01=(a01+a02);
  a02=(a01==a14);
  a02=(!a02);
  a03=casadi_nan;
  a02=(a02?a03:0);
  a03=(a00+a02);
  if (res[0]!=0) res[0][0]=a03;
  a11=arg[7]? arg[7][1] : 0;
  a23=(a11+a02);
  if (res[0]!=0) res[0][1]=a23;
  a28=(a26*a00);
  a18=arg[0]? arg[0][21] : 0;
  a10=arg[6]? arg[6][0] : 0;
  a13=arg[0]? arg[0][20] : 0;
  a10=(a10+a13);
  a13=casadi_fmax(a14,a10);
  a18=(a18?a13:0);
  a13=arg[0]? arg[0][22] : 0;
  a13=(a13?a10:0);
  a18=(a18+a13);
  a31=(a31*a18);
  a28=(a28-a31);
  a26=(a26*a11);
  a28=(a28+a26);
  a28=(a28-a40);
  a28=(a28/a16);
  a28=(a28+a02);
  if (res[0]!=0) res[0][2]=a28;
  a27=(a27*a00);
  a20=(a20*a18);
  a27=(a27-a20);
  a15=(a15*a11);
  a27=(a27+a15);
  a12=(a12+a27);
  a12=(a12/a16);
  a12=(a12+a02);
  if (res[1]!=0) res[1][0]=a12;
  a36=(a36*a18);
  a25=(a25*a00);
  a36=(a36-a25);
  a04=(a04*a11);
  a36=(a36-a04);
  a19=(a19+a36);
  a19=(a19/a16);
  a19=(a19+a02);
  if (res[1]!=0) res[1][1]=a19;
  a34=(a34*a18);
  a34=(-a34);
  a34=(a07?a34:0);
  a00=(a29*a00);
  a34=(a34+a00);
  a29=(a29*a11);
  a34=(a34+a29);
  a42=(a42+a34);
  a42=(a42/a16);
  a42=(a42+a02);
  a16=(a08*a42);
  a16=(a07?a16:0);
  a34=(a06*a28);
  a16=(a16+a34);
  if (res[1]!=0) res[1][2]=a16;
  a08=(a08*a28);
  a07=(a07?a08:0);
  a06=(a42*a06);
  a07=(a07-a06);
  a07=(-a07);
  if (res[2]!=0) res[2][0]=a07;
  if (res[3]!=0) res[3][0]=a18;
  a18=(a12<=a14);
  a18=(!a18);
  a07=arg[4]? arg[4][0] : 0;
  a06=arg[8]? arg[8][0] : 0;
  a08=(a12*a06);
  a08=(a07+a08);
  a18=(a18?a08:0);
  a03=casadi_fabs(a03);
  a18=(a18-a03);
  if (res[4]!=0) res[4][0]=a18;
  if (res[4]!=0) res[4][1]=a12;
  a14=(a19<=a14);
  a14=(!a14);
  a03=(a19*a06);
  a07=(a07+a03);
  a14=(a14?a07:0);
  a23=casadi_fabs(a23);
  a14=(a14-a23);
  if (res[4]!=0) res[4][2]=a14;
  if (res[4]!=0) res[4][3]=a19;
  a06=(a42*a06);
  a28=casadi_fabs(a28);
  a06=(a06-a28);
  if (res[4]!=0) res[4][4]=a06;
  if (res[4]!=0) res[4][5]=a42;
  a18=casadi_fmin(a18,a12);
  a18=casadi_fmin(a18,a14);
  a18=casadi_fmin(a18,a19);
  a18=casadi_fmin(a18,a06);
  a18=casadi_fmin(a18,a42);
  a18=(a18+a02);
  if (res[5]!=0) res[5][0]=a18;
  if (res[6]!=0) res[6][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f64(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s59;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_C_rocker_forward:(c[23x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f65(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=23;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f65(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s60;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 45;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 45*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_C_rocker_forward:(c[23x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f66(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=23;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f66(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s61;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 45;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 45*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[23]) */
static int casadi_f67(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a00-a05);
  a04=atan2(a04,a05);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a09=arg[0]? arg[0][0] : 0;
  a10=cos(a07);
  a10=(a06*a10);
  a10=(a09-a10);
  a08=atan2(a08,a10);
  a10=(a08-a07);
  a10=sin(a10);
  a10=(a06*a10);
  a05=casadi_sq(a05);
  a02=casadi_sq(a02);
  a11=casadi_sq(a03);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=sqrt(a05);
  a10=(a10/a05);
  a05=asin(a10);
  a05=(a04-a05);
  a02=-3.1415926535897931e+00;
  a05=(a05+a02);
  a11=(-a05);
  a11=sin(a11);
  a11=(a00*a11);
  if (res[0]!=0) res[0][0]=a11;
  a11=(a05+a01);
  a12=(-a11);
  a12=sin(a12);
  a13=(a12*a03);
  if (res[0]!=0) res[0][1]=a13;
  a13=arg[0]? arg[0][4] : 0;
  a14=casadi_sq(a13);
  if (res[0]!=0) res[0][2]=a14;
  a11=cos(a11);
  a14=(a11*a03);
  if (res[0]!=0) res[0][3]=a14;
  a05=cos(a05);
  a05=(a00*a05);
  if (res[0]!=0) res[0][4]=a05;
  a15=(a07-a08);
  a16=cos(a15);
  a17=(a16*a06);
  if (res[0]!=0) res[0][5]=a17;
  a18=cos(a08);
  a19=(a18*a09);
  if (res[0]!=0) res[0][6]=a19;
  if (res[0]!=0) res[0][7]=a16;
  a12=(a12*a03);
  if (res[0]!=0) res[0][8]=a12;
  a12=(a19*a13);
  if (res[0]!=0) res[0][9]=a12;
  a12=(a17*a13);
  if (res[0]!=0) res[0][10]=a12;
  a15=sin(a15);
  a15=(a06*a15);
  a15=(a13+a15);
  if (res[0]!=0) res[0][11]=a15;
  a15=(-a08);
  a15=sin(a15);
  a15=(a09*a15);
  a13=(a13+a15);
  if (res[0]!=0) res[0][12]=a13;
  a19=(a19-a17);
  if (res[0]!=0) res[0][13]=a19;
  a19=arg[1]? arg[1][0] : 0;
  a17=arg[1]? arg[1][2] : 0;
  a17=(a19*a17);
  a13=arg[1]? arg[1][1] : 0;
  a05=(a05-a14);
  a05=(a13*a05);
  a17=(a17+a05);
  a11=(a11*a19);
  a11=(a11*a03);
  a17=(a17-a11);
  if (res[0]!=0) res[0][14]=a17;
  a11=3.;
  a11=(a11*a13);
  a19=(a19+a11);
  if (res[0]!=0) res[0][15]=a19;
  a19=(a16*a13);
  a19=(a19*a06);
  a18=(a18*a13);
  a18=(a18*a09);
  a19=(a19+a18);
  if (res[0]!=0) res[0][16]=a19;
  a16=(a16*a17);
  if (res[0]!=0) res[0][17]=a16;
  a16=casadi_fabs(a10);
  a17=1.;
  a16=(a16<=a17);
  a16=(!a16);
  a19=2.;
  a16=(a16?a19:0);
  if (res[0]!=0) res[0][18]=a16;
  a16=256.;
  a19=arg[2]? arg[2][0] : 0;
  a18=0.;
  a13=(a19==a18);
  a11=(a13?a17:0);
  a13=(!a13);
  a05=(a01+a02);
  a14=sin(a07);
  a14=(a14*a06);
  a14=(-a14);
  a15=cos(a07);
  a15=(a06*a15);
  a09=(a09-a15);
  a14=atan2(a14,a09);
  a07=(a14-a07);
  a07=sin(a07);
  a06=(a06*a07);
  a07=cos(a01);
  a07=(a03*a07);
  a00=(a00-a07);
  a07=casadi_sq(a00);
  a09=sin(a01);
  a15=casadi_sq(a09);
  a12=casadi_sq(a03);
  a15=(a15*a12);
  a07=(a07+a15);
  a07=sqrt(a07);
  a06=(a06/a07);
  a06=asin(a06);
  a09=(a09*a03);
  a09=atan2(a09,a00);
  a06=(a06-a09);
  a05=(a05-a06);
  a05=(a05-a14);
  a14=casadi_fabs(a05);
  a06=casadi_inf;
  a14=(a14<a06);
  a14=(a14?a17:0);
  a13=(a13?a14:0);
  a11=(a11+a13);
  a17=(a17-a11);
  a16=(a16*a17);
  if (res[0]!=0) res[0][19]=a16;
  a16=(a19==a18);
  a16=(!a16);
  a01=(a01+a02);
  a10=asin(a10);
  a10=(a10-a04);
  a01=(a01-a10);
  a01=(a01-a08);
  a01=(a01-a05);
  a01=(a01*a19);
  a16=(a16?a01:0);
  if (res[0]!=0) res[0][20]=a16;
  a16=arg[2]? arg[2][1] : 0;
  a18=(a18<a16);
  if (res[0]!=0) res[0][21]=a18;
  a18=(!a18);
  if (res[0]!=0) res[0][22]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f67(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s59;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_rocker_forward:(c[35],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f68(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[1]? arg[1][4] : 0;
  a02=arg[4]? arg[4][0] : 0;
  a03=(a01<=a02);
  a04=(!a03);
  a05=arg[1]? arg[1][2] : 0;
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][0] : 0;
  a07=(a07+a02);
  a08=arg[0]? arg[0][1] : 0;
  a07=(a07/a08);
  a08=asin(a07);
  a09=(a06-a08);
  a10=-3.1415926535897931e+00;
  a09=(a09+a10);
  a10=cos(a09);
  a10=(a05*a10);
  a02=(a01-a02);
  a11=(a02/a01);
  a12=casadi_sq(a11);
  a13=(a10*a12);
  a14=arg[0]? arg[0][3] : 0;
  a15=(a13*a14);
  a15=(a04?a15:0);
  a15=(a04?a15:0);
  a16=1.;
  a17=(a03?a16:0);
  a18=casadi_sq(a02);
  a19=arg[0]? arg[0][4] : 0;
  a18=(a18/a19);
  a18=(a16-a18);
  a18=sqrt(a18);
  a18=(a04?a18:0);
  a17=(a17+a18);
  a18=casadi_sq(a17);
  a19=(a10*a18);
  a20=(a19*a14);
  a15=(a15+a20);
  a20=(a17*a18);
  a20=(a01*a20);
  a21=arg[1]? arg[1][6] : 0;
  a21=(a09+a21);
  a22=cos(a21);
  a23=arg[1]? arg[1][3] : 0;
  a24=(a22*a23);
  a25=(a20*a24);
  a15=(a15+a25);
  a25=(a17*a01);
  a26=(a12*a24);
  a27=(a25*a26);
  a27=(a04?a27:0);
  a27=(a04?a27:0);
  a15=(a15+a27);
  a27=(a10*a20);
  a15=(a15-a27);
  a27=(a13*a25);
  a27=(-a27);
  a27=(a04?a27:0);
  a27=(a04?a27:0);
  a15=(a15+a27);
  a27=(a14*a26);
  a27=(-a27);
  a27=(a04?a27:0);
  a27=(a04?a27:0);
  a15=(a15+a27);
  a27=(a24*a18);
  a28=(a14*a27);
  a15=(a15-a28);
  a15=(a00*a15);
  a28=arg[0]? arg[0][6] : 0;
  a29=arg[2]? arg[2][0] : 0;
  a30=(a24*a29);
  a28=(a28-a30);
  a30=(a10-a24);
  a31=arg[2]? arg[2][1] : 0;
  a32=(a30*a31);
  a28=(a28+a32);
  a32=(a14*a12);
  a33=(a04?a32:0);
  a33=(a04?a33:0);
  a34=(a14*a18);
  a33=(a33+a34);
  a33=(a33-a20);
  a35=(a25*a12);
  a36=(-a35);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a33=(a33+a36);
  a36=(a28*a33);
  a15=(a15-a36);
  a36=arg[0]? arg[0][7] : 0;
  a37=(a04?a13:0);
  a37=(a04?a37:0);
  a37=(a37+a19);
  a38=(-a26);
  a38=(a04?a38:0);
  a38=(a04?a38:0);
  a37=(a37+a38);
  a37=(a37-a27);
  a38=(a36*a37);
  a15=(a15-a38);
  a38=arg[0]? arg[0][8] : 0;
  a39=(-a11);
  a39=(a04?a39:0);
  a39=(a38+a39);
  a40=(a17*a39);
  a41=(a11*a38);
  a42=(a30*a41);
  a42=(-a42);
  a42=(a04?a42:0);
  a40=(a40+a42);
  a40=(a11*a40);
  a42=(a11*a30);
  a43=(a04?a02:0);
  a44=arg[0]? arg[0][9] : 0;
  a43=(a43+a44);
  a45=(a17*a43);
  a25=(a14-a25);
  a46=(a11*a25);
  a47=(a04?a46:0);
  a47=(a45+a47);
  a48=(a42*a47);
  a40=(a40+a48);
  a40=(a04?a40:0);
  a48=(a17*a38);
  a49=(a30*a48);
  a47=(a49+a47);
  a39=(a11*a39);
  a39=(a04?a39:0);
  a47=(a47+a39);
  a47=(a17*a47);
  a40=(a40-a47);
  a46=(-a46);
  a46=(a04?a46:0);
  a46=(a46-a45);
  a43=(a11*a43);
  a43=(a04?a43:0);
  a25=(a17*a25);
  a43=(a43-a25);
  a43=(a30*a43);
  a46=(a46+a43);
  a46=(a17*a46);
  a40=(a40-a46);
  a46=(a15/a40);
  if (res[0]!=0) res[0][0]=a46;
  a36=(a30*a36);
  a46=(a11*a36);
  a43=(a28*a41);
  a46=(a46+a43);
  a43=arg[0]? arg[0][10] : 0;
  a43=(a43*a42);
  a46=(a46-a43);
  a46=(a04?a46:0);
  a43=(a46/a40);
  if (res[0]!=0) res[0][1]=a43;
  a35=(a04?a35:0);
  a35=(a04?a35:0);
  a20=(a20+a35);
  a32=(-a32);
  a32=(a04?a32:0);
  a32=(a04?a32:0);
  a20=(a20+a32);
  a20=(a20-a34);
  a34=(a38*a12);
  a34=(a04?a34:0);
  a34=(a04?a34:0);
  a20=(a20+a34);
  a38=(a38*a18);
  a20=(a20+a38);
  a38=(a28*a20);
  a18=(a38/a40);
  a18=(-a18);
  if (res[0]!=0) res[0][2]=a18;
  a00=(a00*a49);
  a36=(a17*a36);
  a00=(a00-a36);
  a28=(a28*a48);
  a00=(a00-a28);
  a28=(a00/a40);
  a28=(-a28);
  if (res[0]!=0) res[0][3]=a28;
  a28=(a37-a33);
  a36=(a28/a40);
  if (res[1]!=0) res[1][0]=a36;
  a42=(a41-a42);
  a42=(a04?a42:0);
  a36=(a42/a40);
  if (res[1]!=0) res[1][1]=a36;
  a36=(a20/a40);
  a36=(-a36);
  if (res[1]!=0) res[1][2]=a36;
  a36=(a17*a30);
  a36=(a36-a48);
  a49=(a36/a40);
  a49=(-a49);
  if (res[1]!=0) res[1][3]=a49;
  a12=(a11*a12);
  a12=(a01*a12);
  a49=(a10*a12);
  a49=(a04?a49:0);
  a18=(a13*a44);
  a49=(a49+a18);
  a49=(a04?a49:0);
  a18=(a19*a02);
  a49=(a49+a18);
  a49=(a04?a49:0);
  a18=(a19*a44);
  a49=(a49+a18);
  a12=(a12*a24);
  a12=(-a12);
  a12=(a04?a12:0);
  a12=(a04?a12:0);
  a12=(a04?a12:0);
  a49=(a49+a12);
  a02=(a02*a27);
  a02=(-a02);
  a02=(a04?a02:0);
  a49=(a49+a02);
  a02=(a44*a26);
  a02=(-a02);
  a02=(a04?a02:0);
  a02=(a04?a02:0);
  a49=(a49+a02);
  a02=(a44*a27);
  a49=(a49-a02);
  a02=arg[0]? arg[0][11] : 0;
  a37=(a37*a02);
  a37=(a49-a37);
  a12=(a37/a40);
  if (res[1]!=0) res[1][4]=a12;
  a02=(a30*a02);
  a12=(a11*a02);
  a12=(a04?a12:0);
  a18=(a10*a48);
  a34=(a11*a44);
  a32=(a10*a34);
  a32=(a04?a32:0);
  a18=(a18+a32);
  a13=(a13*a01);
  a13=(a04?a13:0);
  a13=(a04?a13:0);
  a18=(a18+a13);
  a19=(a19*a01);
  a18=(a18+a19);
  a19=(a17*a14);
  a13=(a19*a24);
  a18=(a18+a13);
  a19=(a10*a19);
  a18=(a18-a19);
  a19=(a48*a24);
  a18=(a18-a19);
  a34=(a34*a24);
  a34=(-a34);
  a34=(a04?a34:0);
  a18=(a18+a34);
  a26=(a26*a01);
  a26=(-a26);
  a26=(a04?a26:0);
  a26=(a04?a26:0);
  a18=(a18+a26);
  a27=(a27*a01);
  a18=(a18-a27);
  a12=(a12-a18);
  a27=(a12/a40);
  if (res[1]!=0) res[1][5]=a27;
  a27=0.;
  if (res[1]!=0) res[1][6]=a27;
  a26=(a10*a41);
  a14=(a11*a14);
  a34=(a14*a24);
  a26=(a26+a34);
  a26=(a04?a26:0);
  a44=(a17*a44);
  a34=(a44*a24);
  a26=(a26+a34);
  a14=(a10*a14);
  a14=(-a14);
  a14=(a04?a14:0);
  a26=(a26+a14);
  a44=(a10*a44);
  a26=(a26-a44);
  a44=(a41*a24);
  a44=(-a44);
  a44=(a04?a44:0);
  a26=(a26+a44);
  a02=(a17*a02);
  a02=(a26+a02);
  a44=(a02/a40);
  if (res[1]!=0) res[1][7]=a44;
  if (res[1]!=0) res[1][8]=a27;
  if (res[1]!=0) res[1][9]=a27;
  if (res[1]!=0) res[1][10]=a27;
  if (res[1]!=0) res[1][11]=a27;
  a09=(-a09);
  a44=sin(a09);
  a44=(a05*a44);
  a44=(a01+a44);
  a21=(-a21);
  a14=sin(a21);
  a14=(a23*a14);
  a44=(a44-a14);
  a33=(a33*a44);
  a49=(a49-a33);
  a33=(a49/a40);
  if (res[1]!=0) res[1][12]=a33;
  a41=(a41*a44);
  a41=(a04?a41:0);
  a41=(a41-a18);
  a18=(a41/a40);
  if (res[1]!=0) res[1][13]=a18;
  a18=(a20*a44);
  a33=(a18/a40);
  a33=(-a33);
  if (res[1]!=0) res[1][14]=a33;
  a48=(a48*a44);
  a26=(a26+a48);
  a48=(a26/a40);
  if (res[1]!=0) res[1][15]=a48;
  a48=arg[0]? arg[0][16] : 0;
  a33=arg[5]? arg[5][0] : 0;
  a14=arg[0]? arg[0][15] : 0;
  a34=arg[0]? arg[0][12] : 0;
  a06=(a08-a06);
  a34=(a34-a06);
  a19=arg[0]? arg[0][13] : 0;
  a34=(a34-a19);
  a19=arg[0]? arg[0][14] : 0;
  a19=(a34-a19);
  a13=arg[3]? arg[3][0] : 0;
  a19=(a19*a13);
  a14=(a14?a19:0);
  a33=(a33+a14);
  a14=casadi_fmax(a27,a33);
  a48=(a48?a14:0);
  a14=arg[0]? arg[0][17] : 0;
  a14=(a14?a33:0);
  a48=(a48+a14);
  if (res[2]!=0) res[2][0]=a48;
  a14=-1.5707963267948966e+00;
  a03=(a03?a14:0);
  a11=acos(a11);
  a11=(-a11);
  a04=(a04?a11:0);
  a03=(a03+a04);
  a04=(-a03);
  if (res[3]!=0) res[3][0]=a04;
  a11=arg[0]? arg[0][18] : 0;
  if (res[4]!=0) res[4][0]=a11;
  a11=arg[0]? arg[0][19] : 0;
  if (res[4]!=0) res[4][1]=a11;
  if (res[4]!=0) res[4][2]=a09;
  if (res[4]!=0) res[4][3]=a21;
  if (res[5]!=0) res[5][0]=a34;
  if (res[6]!=0) res[6][0]=a27;
  if (res[6]!=0) res[6][1]=a01;
  a34=arg[0]? arg[0][20] : 0;
  if (res[6]!=0) res[6][2]=a34;
  a21=arg[0]? arg[0][21] : 0;
  if (res[6]!=0) res[6][3]=a21;
  a21=arg[0]? arg[0][23] : 0;
  a09=arg[0]? arg[0][22] : 0;
  a11=(a09-a08);
  a14=cos(a11);
  a14=(a23*a14);
  a14=(a21-a14);
  a33=cos(a06);
  a33=(a05*a33);
  a33=(a14+a33);
  if (res[6]!=0) res[6][4]=a33;
  a19=arg[0]? arg[0][24] : 0;
  a11=sin(a11);
  a11=(a23*a11);
  a11=(a19+a11);
  a06=sin(a06);
  a05=(a05*a06);
  a05=(a11+a05);
  if (res[6]!=0) res[6][5]=a05;
  if (res[6]!=0) res[6][6]=a14;
  if (res[6]!=0) res[6][7]=a11;
  if (res[6]!=0) res[6][8]=a21;
  if (res[6]!=0) res[6][9]=a19;
  a19=arg[0]? arg[0][25] : 0;
  if (res[7]!=0) res[7][0]=a19;
  a08=(a08+a09);
  a08=(-a08);
  if (res[7]!=0) res[7][1]=a08;
  if (res[8]!=0) res[8][0]=a27;
  if (res[8]!=0) res[8][1]=a16;
  a08=arg[0]? arg[0][26] : 0;
  if (res[8]!=0) res[8][2]=a08;
  if (res[8]!=0) res[8][3]=a27;
  a04=sin(a04);
  a08=(-a04);
  if (res[8]!=0) res[8][4]=a08;
  a03=cos(a03);
  if (res[8]!=0) res[8][5]=a03;
  a08=(a01*a03);
  a09=arg[0]? arg[0][27] : 0;
  a08=(a08+a09);
  a09=(a08*a04);
  a19=arg[0]? arg[0][28] : 0;
  a21=(a01*a04);
  a19=(a19-a21);
  a21=(a19*a03);
  a09=(a09+a21);
  a09=(-a09);
  if (res[8]!=0) res[8][6]=a09;
  if (res[8]!=0) res[8][7]=a27;
  if (res[8]!=0) res[8][8]=a27;
  if (res[8]!=0) res[8][9]=a16;
  if (res[8]!=0) res[8][10]=a27;
  a24=(a24-a10);
  if (res[8]!=0) res[8][11]=a24;
  if (res[8]!=0) res[8][12]=a16;
  if (res[8]!=0) res[8][13]=a27;
  a24=arg[0]? arg[0][29] : 0;
  if (res[8]!=0) res[8][14]=a24;
  if (res[8]!=0) res[8][15]=a27;
  if (res[8]!=0) res[8][16]=a03;
  if (res[8]!=0) res[8][17]=a04;
  a19=(a19*a04);
  a08=(a08*a03);
  a19=(a19-a08);
  a19=(-a19);
  if (res[8]!=0) res[8][18]=a19;
  if (res[8]!=0) res[8][19]=a27;
  if (res[8]!=0) res[8][20]=a16;
  if (res[8]!=0) res[8][21]=a27;
  if (res[8]!=0) res[8][22]=a27;
  if (res[8]!=0) res[8][23]=a44;
  if (res[9]!=0) res[9][0]=a27;
  a44=arg[0]? arg[0][30] : 0;
  if (res[9]!=0) res[9][1]=a44;
  a44=arg[0]? arg[0][31] : 0;
  a44=(a48-a44);
  a19=arg[0]? arg[0][32] : 0;
  a44=(a44-a19);
  if (res[9]!=0) res[9][2]=a44;
  a22=(a22*a29);
  a22=(a22*a23);
  a23=arg[0]? arg[0][33] : 0;
  a48=(a48+a23);
  a31=(a31*a30);
  a48=(a48+a31);
  a22=(a22-a48);
  if (res[9]!=0) res[9][3]=a22;
  if (res[10]!=0) res[10][0]=a27;
  a22=(-a07);
  if (res[10]!=0) res[10][1]=a22;
  a34=(a34-a33);
  a17=casadi_fabs(a17);
  a01=(a01*a17);
  a34=(a34+a01);
  a34=(-a34);
  if (res[11]!=0) res[11][0]=a34;
  if (res[11]!=0) res[11][1]=a16;
  a07=casadi_fabs(a07);
  a07=(a07<=a16);
  a07=(!a07);
  a01=2.;
  a07=(a07?a01:0);
  a01=64.;
  a34=(a27<=a34);
  a34=(a34?a16:0);
  a34=(a16-a34);
  a01=(a01*a34);
  a07=(a07+a01);
  a01=128.;
  a27=(a40!=a27);
  a40=casadi_fabs(a40);
  a34=casadi_inf;
  a40=(a40<a34);
  a26=casadi_fabs(a26);
  a26=(a26<a34);
  a18=casadi_fabs(a18);
  a18=(a18<a34);
  a41=casadi_fabs(a41);
  a41=(a41<a34);
  a49=casadi_fabs(a49);
  a49=(a49<a34);
  a02=casadi_fabs(a02);
  a02=(a02<a34);
  a12=casadi_fabs(a12);
  a12=(a12<a34);
  a37=casadi_fabs(a37);
  a37=(a37<a34);
  a36=casadi_fabs(a36);
  a36=(a36<a34);
  a20=casadi_fabs(a20);
  a20=(a20<a34);
  a42=casadi_fabs(a42);
  a42=(a42<a34);
  a28=casadi_fabs(a28);
  a28=(a28<a34);
  a00=casadi_fabs(a00);
  a00=(a00<a34);
  a38=casadi_fabs(a38);
  a38=(a38<a34);
  a46=casadi_fabs(a46);
  a46=(a46<a34);
  a15=casadi_fabs(a15);
  a15=(a15<a34);
  a15=(a15?a16:0);
  a46=(a46?a15:0);
  a38=(a38?a46:0);
  a00=(a00?a38:0);
  a28=(a28?a00:0);
  a42=(a42?a28:0);
  a20=(a20?a42:0);
  a36=(a36?a20:0);
  a37=(a37?a36:0);
  a12=(a12?a37:0);
  a02=(a02?a12:0);
  a49=(a49?a02:0);
  a41=(a41?a49:0);
  a18=(a18?a41:0);
  a26=(a26?a18:0);
  a40=(a40?a26:0);
  a27=(a27?a40:0);
  a16=(a16-a27);
  a01=(a01*a16);
  a07=(a07+a01);
  a01=arg[0]? arg[0][34] : 0;
  a07=(a07+a01);
  if (res[12]!=0) res[12][0]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f68(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s62;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_B_rocker_forward:(c[35x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f69(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=35;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f69(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s63;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 50;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 50*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_B_rocker_forward:(c[35x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f70(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=35;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f70(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s64;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 50;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 50*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_rocker_forward_consts:(geom[7],loads[3],spring[2])->(c[35]) */
static int casadi_f71(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[0]? arg[0][6] : 0;
  a09=cos(a08);
  a09=(a07*a09);
  a09=(a06-a09);
  a10=casadi_sq(a09);
  a11=sin(a08);
  a12=casadi_sq(a11);
  a13=casadi_sq(a07);
  a12=(a12*a13);
  a10=(a10+a12);
  a10=sqrt(a10);
  if (res[0]!=0) res[0][1]=a10;
  a11=(a11*a07);
  a11=atan2(a11,a09);
  if (res[0]!=0) res[0][2]=a11;
  a09=(a01-a02);
  a10=cos(a09);
  a10=(a00*a10);
  if (res[0]!=0) res[0][3]=a10;
  a12=arg[0]? arg[0][4] : 0;
  a13=casadi_sq(a12);
  if (res[0]!=0) res[0][4]=a13;
  a13=arg[1]? arg[1][0] : 0;
  a14=3.;
  a15=arg[1]? arg[1][1] : 0;
  a16=(a14*a15);
  a16=(a13+a16);
  if (res[0]!=0) res[0][5]=a16;
  a17=arg[1]? arg[1][2] : 0;
  a18=(a13*a17);
  if (res[0]!=0) res[0][6]=a18;
  a18=cos(a02);
  a18=(a03*a18);
  a19=(a18*a15);
  a10=(a10*a15);
  a19=(a19+a10);
  if (res[0]!=0) res[0][7]=a19;
  if (res[0]!=0) res[0][8]=a18;
  a09=sin(a09);
  a09=(a00*a09);
  if (res[0]!=0) res[0][9]=a09;
  a18=(a18*a16);
  if (res[0]!=0) res[0][10]=a18;
  a18=(-a02);
  a16=sin(a18);
  a16=(a03*a16);
  a16=(a12+a16);
  if (res[0]!=0) res[0][11]=a16;
  a16=-3.1415926535897931e+00;
  a09=(a08+a16);
  if (res[0]!=0) res[0][12]=a09;
  if (res[0]!=0) res[0][13]=a02;
  a16=(a08+a16);
  a09=sin(a01);
  a09=(a09*a00);
  a09=(-a09);
  a19=cos(a01);
  a19=(a00*a19);
  a19=(a03-a19);
  a09=atan2(a09,a19);
  a19=(a09-a01);
  a19=sin(a19);
  a19=(a00*a19);
  a10=cos(a08);
  a10=(a07*a10);
  a06=(a06-a10);
  a10=casadi_sq(a06);
  a20=sin(a08);
  a21=casadi_sq(a20);
  a22=casadi_sq(a07);
  a21=(a21*a22);
  a10=(a10+a21);
  a10=sqrt(a10);
  a19=(a19/a10);
  a19=asin(a19);
  a20=(a20*a07);
  a20=atan2(a20,a06);
  a19=(a19-a20);
  a16=(a16-a19);
  a16=(a16-a09);
  if (res[0]!=0) res[0][14]=a16;
  a09=arg[2]? arg[2][0] : 0;
  a19=0.;
  a20=(a09==a19);
  a20=(!a20);
  if (res[0]!=0) res[0][15]=a20;
  a20=arg[2]? arg[2][1] : 0;
  a20=(a19<a20);
  if (res[0]!=0) res[0][16]=a20;
  a20=(!a20);
  if (res[0]!=0) res[0][17]=a20;
  if (res[0]!=0) res[0][18]=a18;
  a20=(-a04);
  if (res[0]!=0) res[0][19]=a20;
  a20=cos(a02);
  a20=(a03*a20);
  a04=cos(a04);
  a04=(a00*a04);
  a04=(a20-a04);
  if (res[0]!=0) res[0][20]=a04;
  a04=sin(a02);
  a04=(a03*a04);
  a04=(a12-a04);
  a05=(a05+a04);
  if (res[0]!=0) res[0][21]=a05;
  a11=(a11+a08);
  if (res[0]!=0) res[0][22]=a11;
  if (res[0]!=0) res[0][23]=a20;
  if (res[0]!=0) res[0][24]=a04;
  a04=3.1415926535897931e+00;
  a04=(a04-a02);
  if (res[0]!=0) res[0][25]=a04;
  a04=cos(a02);
  a04=(a03*a04);
  a20=(-a04);
  if (res[0]!=0) res[0][26]=a20;
  a01=(a01-a02);
  a02=sin(a01);
  a02=(a00*a02);
  if (res[0]!=0) res[0][27]=a02;
  a01=cos(a01);
  a00=(a00*a01);
  if (res[0]!=0) res[0][28]=a00;
  a18=sin(a18);
  a03=(a03*a18);
  a12=(a12+a03);
  if (res[0]!=0) res[0][29]=a12;
  a14=(a14*a15);
  a14=(a13+a14);
  if (res[0]!=0) res[0][30]=a14;
  a00=(a00*a15);
  if (res[0]!=0) res[0][31]=a00;
  a04=(a04*a15);
  if (res[0]!=0) res[0][32]=a04;
  a13=(a13*a17);
  if (res[0]!=0) res[0][33]=a13;
  a13=256.;
  a17=1.;
  a09=(a09==a19);
  a19=(a09?a17:0);
  a09=(!a09);
  a16=casadi_fabs(a16);
  a04=casadi_inf;
  a16=(a16<a04);
  a16=(a16?a17:0);
  a09=(a09?a16:0);
  a19=(a19+a09);
  a17=(a17-a19);
  a13=(a13*a17);
  if (res[0]!=0) res[0][34]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f71(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s62;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f72(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[5]? arg[5][0] : 0;
  a01=(a01+a02);
  a03=arg[0]? arg[0][1] : 0;
  a01=(a01/a03);
  a03=casadi_fabs(a01);
  a04=1.;
  a03=(a03<=a04);
  a03=(!a03);
  a05=2.;
  a03=(a03?a05:0);
  a05=64.;
  a06=0.;
  a07=arg[0]? arg[0][5] : 0;
  a08=arg[0]? arg[0][3] : 0;
  a09=arg[1]? arg[1][3] : 0;
  a10=arg[0]? arg[0][2] : 0;
  a01=asin(a01);
  a10=(a10-a01);
  a10=cos(a10);
  a10=(a09*a10);
  a08=(a08-a10);
  a10=arg[1]? arg[1][2] : 0;
  a11=arg[0]? arg[0][4] : 0;
  a12=(a01-a11);
  a13=cos(a12);
  a13=(a10*a13);
  a08=(a08+a13);
  a07=(a07-a08);
  a08=arg[1]? arg[1][4] : 0;
  a13=(a08<=a02);
  a14=(a13?a04:0);
  a13=(!a13);
  a02=(a08-a02);
  a15=casadi_sq(a02);
  a16=arg[0]? arg[0][6] : 0;
  a15=(a15/a16);
  a15=(a04-a15);
  a15=sqrt(a15);
  a15=(a13?a15:0);
  a14=(a14+a15);
  a15=casadi_fabs(a14);
  a15=(a08*a15);
  a07=(a07+a15);
  a07=(-a07);
  a07=(a06<=a07);
  a07=(a07?a04:0);
  a07=(a04-a07);
  a05=(a05*a07);
  a03=(a03+a05);
  a05=128.;
  a07=(a02/a08);
  a15=arg[0]? arg[0][7] : 0;
  a16=(-a07);
  a16=(a13?a16:0);
  a16=(a15+a16);
  a17=(a14*a16);
  a11=(a11-a01);
  a01=-3.1415926535897931e+00;
  a11=(a11+a01);
  a01=cos(a11);
  a01=(a10*a01);
  a18=arg[1]? arg[1][6] : 0;
  a18=(a11+a18);
  a19=cos(a18);
  a19=(a19*a09);
  a20=(a01-a19);
  a21=(a07*a15);
  a22=(a20*a21);
  a22=(-a22);
  a22=(a13?a22:0);
  a17=(a17+a22);
  a17=(a07*a17);
  a22=(a07*a20);
  a23=(a13?a02:0);
  a24=arg[0]? arg[0][8] : 0;
  a23=(a23+a24);
  a25=(a14*a23);
  a26=arg[0]? arg[0][9] : 0;
  a27=(a14*a08);
  a28=(a26-a27);
  a29=(a07*a28);
  a30=(a13?a29:0);
  a30=(a25+a30);
  a31=(a22*a30);
  a17=(a17+a31);
  a17=(a13?a17:0);
  a31=(a14*a15);
  a32=(a20*a31);
  a30=(a32+a30);
  a16=(a07*a16);
  a16=(a13?a16:0);
  a30=(a30+a16);
  a30=(a14*a30);
  a17=(a17-a30);
  a29=(-a29);
  a29=(a13?a29:0);
  a29=(a29-a25);
  a23=(a07*a23);
  a23=(a13?a23:0);
  a28=(a14*a28);
  a23=(a23-a28);
  a23=(a20*a23);
  a29=(a29+a23);
  a29=(a14*a29);
  a17=(a17-a29);
  a29=(a17!=a06);
  a23=casadi_fabs(a17);
  a28=casadi_inf;
  a23=(a23<a28);
  a25=(a01*a21);
  a30=(a07*a26);
  a16=(a30*a19);
  a25=(a25+a16);
  a25=(a13?a25:0);
  a16=(a14*a24);
  a33=(a16*a19);
  a25=(a25+a33);
  a30=(a01*a30);
  a30=(-a30);
  a30=(a13?a30:0);
  a25=(a25+a30);
  a16=(a01*a16);
  a25=(a25-a16);
  a16=(a21*a19);
  a16=(-a16);
  a16=(a13?a16:0);
  a25=(a25+a16);
  a11=(-a11);
  a11=sin(a11);
  a10=(a10*a11);
  a10=(a08+a10);
  a18=(-a18);
  a18=sin(a18);
  a09=(a09*a18);
  a10=(a10-a09);
  a09=(a31*a10);
  a09=(a25+a09);
  a18=casadi_fabs(a09);
  a18=(a18<a28);
  a11=casadi_sq(a14);
  a16=(a14*a11);
  a16=(a08*a16);
  a30=casadi_sq(a07);
  a33=(a27*a30);
  a34=(a13?a33:0);
  a34=(a13?a34:0);
  a34=(a16+a34);
  a35=(a26*a30);
  a36=(-a35);
  a36=(a13?a36:0);
  a36=(a13?a36:0);
  a34=(a34+a36);
  a36=(a26*a11);
  a34=(a34-a36);
  a37=(a15*a30);
  a37=(a13?a37:0);
  a37=(a13?a37:0);
  a34=(a34+a37);
  a15=(a15*a11);
  a34=(a34+a15);
  a15=(a34*a10);
  a37=casadi_fabs(a15);
  a37=(a37<a28);
  a38=(a21*a10);
  a38=(a13?a38:0);
  a39=(a01*a31);
  a40=(a07*a24);
  a41=(a01*a40);
  a41=(a13?a41:0);
  a39=(a39+a41);
  a41=(a01*a30);
  a42=(a41*a08);
  a42=(a13?a42:0);
  a42=(a13?a42:0);
  a39=(a39+a42);
  a42=(a01*a11);
  a43=(a42*a08);
  a39=(a39+a43);
  a43=(a14*a26);
  a44=(a43*a19);
  a39=(a39+a44);
  a43=(a01*a43);
  a39=(a39-a43);
  a43=(a31*a19);
  a39=(a39-a43);
  a40=(a40*a19);
  a40=(-a40);
  a40=(a13?a40:0);
  a39=(a39+a40);
  a40=(a30*a19);
  a43=(a40*a08);
  a43=(-a43);
  a43=(a13?a43:0);
  a43=(a13?a43:0);
  a39=(a39+a43);
  a11=(a19*a11);
  a43=(a11*a08);
  a39=(a39-a43);
  a38=(a38-a39);
  a43=casadi_fabs(a38);
  a43=(a43<a28);
  a30=(a07*a30);
  a08=(a08*a30);
  a30=(a01*a08);
  a30=(a13?a30:0);
  a44=(a41*a24);
  a30=(a30+a44);
  a30=(a13?a30:0);
  a44=(a42*a02);
  a30=(a30+a44);
  a30=(a13?a30:0);
  a44=(a42*a24);
  a30=(a30+a44);
  a08=(a08*a19);
  a08=(-a08);
  a08=(a13?a08:0);
  a08=(a13?a08:0);
  a08=(a13?a08:0);
  a30=(a30+a08);
  a02=(a02*a11);
  a02=(-a02);
  a02=(a13?a02:0);
  a30=(a30+a02);
  a02=(a24*a40);
  a02=(-a02);
  a02=(a13?a02:0);
  a02=(a13?a02:0);
  a30=(a30+a02);
  a24=(a24*a11);
  a30=(a30-a24);
  a35=(a13?a35:0);
  a35=(a13?a35:0);
  a35=(a35+a36);
  a35=(a35-a16);
  a33=(-a33);
  a33=(a13?a33:0);
  a33=(a13?a33:0);
  a35=(a35+a33);
  a10=(a35*a10);
  a10=(a30-a10);
  a33=casadi_fabs(a10);
  a33=(a33<a28);
  a36=arg[0]? arg[0][10] : 0;
  a24=(a20*a36);
  a02=(a14*a24);
  a25=(a25+a02);
  a02=casadi_fabs(a25);
  a02=(a02<a28);
  a24=(a07*a24);
  a24=(a13?a24:0);
  a24=(a24-a39);
  a39=casadi_fabs(a24);
  a39=(a39<a28);
  a08=(a13?a41:0);
  a08=(a13?a08:0);
  a08=(a08+a42);
  a44=(-a40);
  a44=(a13?a44:0);
  a44=(a13?a44:0);
  a08=(a08+a44);
  a08=(a08-a11);
  a36=(a08*a36);
  a30=(a30-a36);
  a36=casadi_fabs(a30);
  a36=(a36<a28);
  a44=(a14*a20);
  a44=(a44-a31);
  a45=casadi_fabs(a44);
  a45=(a45<a28);
  a46=casadi_fabs(a34);
  a46=(a46<a28);
  a47=(a21-a22);
  a48=(a13?a47:0);
  a48=casadi_fabs(a48);
  a48=(a48<a28);
  a49=(a08-a35);
  a50=casadi_fabs(a49);
  a50=(a50<a28);
  a51=arg[0]? arg[0][11] : 0;
  a32=(a51*a32);
  a52=arg[0]? arg[0][12] : 0;
  a53=(a20*a52);
  a54=(a14*a53);
  a32=(a32-a54);
  a54=arg[0]? arg[0][13] : 0;
  a55=arg[2]? arg[2][0] : 0;
  a55=(a19*a55);
  a54=(a54-a55);
  a55=arg[2]? arg[2][1] : 0;
  a20=(a20*a55);
  a54=(a54+a20);
  a31=(a54*a31);
  a32=(a32-a31);
  a31=casadi_fabs(a32);
  a31=(a31<a28);
  a20=(a54*a34);
  a55=casadi_fabs(a20);
  a55=(a55<a28);
  a53=(a07*a53);
  a21=(a54*a21);
  a53=(a53+a21);
  a21=arg[0]? arg[0][14] : 0;
  a21=(a21*a22);
  a53=(a53-a21);
  a53=(a13?a53:0);
  a21=casadi_fabs(a53);
  a21=(a21<a28);
  a22=(a41*a26);
  a22=(a13?a22:0);
  a22=(a13?a22:0);
  a42=(a42*a26);
  a22=(a22+a42);
  a19=(a16*a19);
  a22=(a22+a19);
  a19=(a27*a40);
  a19=(a13?a19:0);
  a19=(a13?a19:0);
  a22=(a22+a19);
  a01=(a01*a16);
  a22=(a22-a01);
  a41=(a41*a27);
  a41=(-a41);
  a41=(a13?a41:0);
  a41=(a13?a41:0);
  a22=(a22+a41);
  a40=(a26*a40);
  a40=(-a40);
  a40=(a13?a40:0);
  a40=(a13?a40:0);
  a22=(a22+a40);
  a26=(a26*a11);
  a22=(a22-a26);
  a51=(a51*a22);
  a54=(a54*a35);
  a51=(a51-a54);
  a52=(a52*a08);
  a51=(a51-a52);
  a52=casadi_fabs(a51);
  a52=(a52<a28);
  a52=(a52?a04:0);
  a21=(a21?a52:0);
  a55=(a55?a21:0);
  a31=(a31?a55:0);
  a50=(a50?a31:0);
  a48=(a48?a50:0);
  a46=(a46?a48:0);
  a45=(a45?a46:0);
  a36=(a36?a45:0);
  a39=(a39?a36:0);
  a02=(a02?a39:0);
  a33=(a33?a02:0);
  a43=(a43?a33:0);
  a37=(a37?a43:0);
  a18=(a18?a37:0);
  a23=(a23?a18:0);
  a29=(a29?a23:0);
  a04=(a04-a29);
  a05=(a05*a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][15] : 0;
  a03=(a03+a05);
  a05=(a03==a06);
  a05=(!a05);
  a04=casadi_nan;
  a05=(a05?a04:0);
  a04=(a00+a05);
  if (res[0]!=0) res[0][0]=a04;
  a25=(a25*a00);
  a29=arg[0]? arg[0][20] : 0;
  a23=arg[6]? arg[6][0] : 0;
  a18=arg[0]? arg[0][19] : 0;
  a37=arg[0]? arg[0][16] : 0;
  a37=(a37-a12);
  a12=arg[0]? arg[0][17] : 0;
  a37=(a37-a12);
  a12=arg[0]? arg[0][18] : 0;
  a37=(a37-a12);
  a12=arg[3]? arg[3][0] : 0;
  a37=(a37*a12);
  a18=(a18?a37:0);
  a23=(a23+a18);
  a18=casadi_fmax(a06,a23);
  a29=(a29?a18:0);
  a18=arg[0]? arg[0][21] : 0;
  a18=(a18?a23:0);
  a29=(a29+a18);
  a44=(a44*a29);
  a25=(a25-a44);
  a44=arg[7]? arg[7][2] : 0;
  a09=(a09*a44);
  a25=(a25+a09);
  a25=(a25-a32);
  a25=(a25/a17);
  a25=(a25+a05);
  if (res[0]!=0) res[0][1]=a25;
  a32=(a44+a05);
  if (res[0]!=0) res[0][2]=a32;
  a49=(a49*a29);
  a30=(a30*a00);
  a49=(a49+a30);
  a10=(a10*a44);
  a49=(a49+a10);
  a51=(a51+a49);
  a51=(a51/a17);
  a51=(a51+a05);
  if (res[1]!=0) res[1][0]=a51;
  a47=(a47*a29);
  a47=(a13?a47:0);
  a24=(a24*a00);
  a47=(a47+a24);
  a38=(a38*a44);
  a47=(a47+a38);
  a53=(a53+a47);
  a53=(a53/a17);
  a53=(a53+a05);
  a47=(a07*a53);
  a47=(a13?a47:0);
  a38=(a14*a25);
  a47=(a47+a38);
  if (res[1]!=0) res[1][1]=a47;
  a34=(a34*a29);
  a15=(a15*a44);
  a34=(a34+a15);
  a20=(a20+a34);
  a20=(a20/a17);
  a20=(a05-a20);
  if (res[1]!=0) res[1][2]=a20;
  a07=(a07*a25);
  a13=(a13?a07:0);
  a14=(a53*a14);
  a13=(a13-a14);
  a13=(-a13);
  if (res[2]!=0) res[2][0]=a13;
  if (res[3]!=0) res[3][0]=a29;
  a29=(a51<=a06);
  a29=(!a29);
  a13=arg[4]? arg[4][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a07=(a51*a14);
  a07=(a13+a07);
  a29=(a29?a07:0);
  a04=casadi_fabs(a04);
  a29=(a29-a04);
  if (res[4]!=0) res[4][0]=a29;
  if (res[4]!=0) res[4][1]=a51;
  a04=(a53*a14);
  a25=casadi_fabs(a25);
  a04=(a04-a25);
  if (res[4]!=0) res[4][2]=a04;
  if (res[4]!=0) res[4][3]=a53;
  a06=(a20<=a06);
  a06=(!a06);
  a14=(a20*a14);
  a13=(a13+a14);
  a06=(a06?a13:0);
  a32=casadi_fabs(a32);
  a06=(a06-a32);
  if (res[4]!=0) res[4][4]=a06;
  if (res[4]!=0) res[4][5]=a20;
  a29=casadi_fmin(a29,a51);
  a29=casadi_fmin(a29,a04);
  a29=casadi_fmin(a29,a53);
  a29=casadi_fmin(a29,a06);
  a29=casadi_fmin(a29,a20);
  a29=(a29+a05);
  if (res[5]!=0) res[5][0]=a29;
  if (res[6]!=0) res[6][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f72(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s65;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_B_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f73(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f73(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s66;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 56;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 56*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_B_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f74(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f74(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s67;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 56;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 56*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[22]) */
static int casadi_f75(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a08=cos(a07);
  a08=(a06*a08);
  a08=(a05-a08);
  a09=casadi_sq(a08);
  a10=sin(a07);
  a11=casadi_sq(a10);
  a12=casadi_sq(a06);
  a11=(a11*a12);
  a09=(a09+a11);
  a09=sqrt(a09);
  if (res[0]!=0) res[0][1]=a09;
  a10=(a10*a06);
  a10=atan2(a10,a08);
  a08=(a10+a07);
  if (res[0]!=0) res[0][2]=a08;
  a08=cos(a02);
  a08=(a03*a08);
  if (res[0]!=0) res[0][3]=a08;
  if (res[0]!=0) res[0][4]=a10;
  a04=cos(a04);
  a04=(a00*a04);
  a08=(a08-a04);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][4] : 0;
  a04=casadi_sq(a08);
  if (res[0]!=0) res[0][6]=a04;
  a04=cos(a02);
  a04=(a03*a04);
  if (res[0]!=0) res[0][7]=a04;
  a10=(a01-a02);
  a09=sin(a10);
  a09=(a00*a09);
  if (res[0]!=0) res[0][8]=a09;
  a10=cos(a10);
  a10=(a00*a10);
  if (res[0]!=0) res[0][9]=a10;
  a09=(-a02);
  a09=sin(a09);
  a09=(a03*a09);
  a08=(a08+a09);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[1]? arg[1][0] : 0;
  a09=3.;
  a11=arg[1]? arg[1][1] : 0;
  a09=(a09*a11);
  a09=(a08+a09);
  if (res[0]!=0) res[0][11]=a09;
  a12=(a04*a11);
  a10=(a10*a11);
  a12=(a12+a10);
  if (res[0]!=0) res[0][12]=a12;
  a12=arg[1]? arg[1][2] : 0;
  a08=(a08*a12);
  if (res[0]!=0) res[0][13]=a08;
  a04=(a04*a09);
  if (res[0]!=0) res[0][14]=a04;
  a04=256.;
  a09=1.;
  a08=arg[2]? arg[2][0] : 0;
  a12=0.;
  a10=(a08==a12);
  a11=(a10?a09:0);
  a10=(!a10);
  a13=-3.1415926535897931e+00;
  a14=(a07+a13);
  a15=sin(a01);
  a15=(a15*a00);
  a15=(-a15);
  a16=cos(a01);
  a16=(a00*a16);
  a03=(a03-a16);
  a15=atan2(a15,a03);
  a01=(a15-a01);
  a01=sin(a01);
  a00=(a00*a01);
  a01=cos(a07);
  a01=(a06*a01);
  a05=(a05-a01);
  a01=casadi_sq(a05);
  a03=sin(a07);
  a16=casadi_sq(a03);
  a17=casadi_sq(a06);
  a16=(a16*a17);
  a01=(a01+a16);
  a01=sqrt(a01);
  a00=(a00/a01);
  a00=asin(a00);
  a03=(a03*a06);
  a03=atan2(a03,a05);
  a00=(a00-a03);
  a14=(a14-a00);
  a14=(a14-a15);
  a15=casadi_fabs(a14);
  a00=casadi_inf;
  a15=(a15<a00);
  a15=(a15?a09:0);
  a10=(a10?a15:0);
  a11=(a11+a10);
  a09=(a09-a11);
  a04=(a04*a09);
  if (res[0]!=0) res[0][15]=a04;
  a07=(a07+a13);
  if (res[0]!=0) res[0][16]=a07;
  if (res[0]!=0) res[0][17]=a02;
  if (res[0]!=0) res[0][18]=a14;
  a08=(a08==a12);
  a08=(!a08);
  if (res[0]!=0) res[0][19]=a08;
  a08=arg[2]? arg[2][1] : 0;
  a12=(a12<a08);
  if (res[0]!=0) res[0][20]=a12;
  a12=(!a12);
  if (res[0]!=0) res[0][21]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f75(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s65;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_rocker_forward:(c[16],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f76(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a04=(a00-a01);
  a05=(a04/a00);
  a06=arg[1]? arg[1][5] : 0;
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][0] : 0;
  a01=(a01/a08);
  a08=(-a01);
  a08=asin(a08);
  a09=(a07+a08);
  a10=(a06-a09);
  a11=cos(a10);
  a12=(a05*a11);
  a13=arg[0]? arg[0][2] : 0;
  a12=(a12*a13);
  a14=arg[1]? arg[1][2] : 0;
  a15=arg[0]? arg[0][4] : 0;
  a16=arg[1]? arg[1][1] : 0;
  a06=(a09-a06);
  a17=sin(a06);
  a17=(a16*a17);
  a18=arg[0]? arg[0][3] : 0;
  a18=(a17/a18);
  a19=asin(a18);
  a20=(a15-a19);
  a21=-3.1415926535897931e+00;
  a20=(a20+a21);
  a21=cos(a20);
  a21=(a14*a21);
  a22=arg[1]? arg[1][3] : 0;
  a23=arg[1]? arg[1][6] : 0;
  a23=(a20+a23);
  a24=cos(a23);
  a25=(a22*a24);
  a26=(a21-a25);
  a12=(a12*a26);
  a12=(a12*a16);
  a27=arg[1]? arg[1][0] : 0;
  a28=cos(a09);
  a28=(a27*a28);
  a29=arg[2]? arg[2][1] : 0;
  a30=(a28*a29);
  a31=(a11*a16);
  a32=(a31*a29);
  a32=(a30+a32);
  a33=(a26*a32);
  a34=(a05*a33);
  a35=(a05*a31);
  a36=arg[0]? arg[0][5] : 0;
  a37=arg[2]? arg[2][0] : 0;
  a38=(a25*a37);
  a36=(a36-a38);
  a38=(a26*a29);
  a36=(a36+a38);
  a38=(a35*a36);
  a34=(a34+a38);
  a12=(a12-a34);
  a12=(a03?a12:0);
  a34=(a05*a26);
  a38=1.;
  a39=(a02?a38:0);
  a40=casadi_sq(a04);
  a41=arg[0]? arg[0][6] : 0;
  a40=(a40/a41);
  a40=(a38-a40);
  a40=sqrt(a40);
  a40=(a03?a40:0);
  a39=(a39+a40);
  a40=(a39*a00);
  a41=(a28-a40);
  a42=(a05*a41);
  a42=(a03?a42:0);
  a43=(-a09);
  a44=sin(a43);
  a44=(a27*a44);
  a45=(a03?a04:0);
  a45=(a44+a45);
  a46=(a39*a45);
  a42=(a42+a46);
  a42=(a34*a42);
  a42=(-a42);
  a42=(a03?a42:0);
  a46=(a39*a26);
  a47=(a39*a31);
  a45=(a05*a45);
  a45=(a03?a45:0);
  a45=(a47+a45);
  a41=(a39*a41);
  a45=(a45-a41);
  a45=(a46*a45);
  a42=(a42+a45);
  a45=casadi_sq(a05);
  a41=(a11*a45);
  a41=(a41*a26);
  a41=(a41*a16);
  a41=(a03?a41:0);
  a41=(a03?a41:0);
  a42=(a42+a41);
  a41=(a12/a42);
  if (res[0]!=0) res[0][0]=a41;
  a41=(a45*a28);
  a48=(a03?a41:0);
  a48=(a03?a48:0);
  a49=casadi_sq(a39);
  a50=(a49*a28);
  a48=(a48+a50);
  a51=(a39*a49);
  a51=(a00*a51);
  a48=(a48-a51);
  a52=(a45*a40);
  a53=(-a52);
  a53=(a03?a53:0);
  a53=(a03?a53:0);
  a48=(a48+a53);
  a53=(a36*a48);
  a54=(a45*a21);
  a55=(a03?a54:0);
  a55=(a03?a55:0);
  a56=(a49*a21);
  a55=(a55+a56);
  a57=(a45*a25);
  a58=(-a57);
  a58=(a03?a58:0);
  a58=(a03?a58:0);
  a55=(a55+a58);
  a58=(a49*a25);
  a55=(a55-a58);
  a32=(a32*a55);
  a53=(a53+a32);
  a32=(a57*a40);
  a59=(a54*a28);
  a32=(a32+a59);
  a32=(a03?a32:0);
  a32=(a03?a32:0);
  a59=(a56*a28);
  a32=(a32+a59);
  a59=(a51*a25);
  a32=(a32+a59);
  a59=(a57*a28);
  a59=(-a59);
  a59=(a03?a59:0);
  a59=(a03?a59:0);
  a32=(a32+a59);
  a59=(a58*a28);
  a32=(a32-a59);
  a40=(a54*a40);
  a40=(-a40);
  a40=(a03?a40:0);
  a40=(a03?a40:0);
  a32=(a32+a40);
  a40=(a51*a21);
  a32=(a32-a40);
  a32=(a13*a32);
  a53=(a53-a32);
  a32=(a53/a42);
  if (res[0]!=0) res[0][1]=a32;
  a52=(a03?a52:0);
  a52=(a03?a52:0);
  a51=(a51+a52);
  a41=(-a41);
  a41=(a03?a41:0);
  a41=(a03?a41:0);
  a51=(a51+a41);
  a51=(a51-a50);
  a50=(a45*a31);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a51=(a51+a50);
  a49=(a49*a31);
  a51=(a51+a49);
  a49=(a36*a51);
  a31=(a49/a42);
  if (res[0]!=0) res[0][2]=a31;
  a33=(a39*a33);
  a36=(a47*a36);
  a33=(a33+a36);
  a13=(a13*a47);
  a13=(a13*a26);
  a33=(a33-a13);
  a13=(a33/a42);
  a13=(-a13);
  if (res[0]!=0) res[0][3]=a13;
  a34=(a35-a34);
  a34=(-a34);
  a34=(a03?a34:0);
  a13=(a34/a42);
  if (res[1]!=0) res[1][0]=a13;
  a13=(a48-a55);
  a36=(a13/a42);
  if (res[1]!=0) res[1][1]=a36;
  a36=(a51/a42);
  if (res[1]!=0) res[1][2]=a36;
  a46=(a47-a46);
  a36=(a46/a42);
  a36=(-a36);
  if (res[1]!=0) res[1][3]=a36;
  a36=0.;
  if (res[1]!=0) res[1][4]=a36;
  if (res[1]!=0) res[1][5]=a36;
  if (res[1]!=0) res[1][6]=a36;
  if (res[1]!=0) res[1][7]=a36;
  a10=sin(a10);
  a10=(a16*a10);
  a10=(a00+a10);
  a26=(a26*a10);
  a31=(a05*a26);
  a31=(-a31);
  a31=(a03?a31:0);
  a50=(a39*a28);
  a41=(a50*a25);
  a52=(a05*a44);
  a32=(a52*a21);
  a32=(a03?a32:0);
  a41=(a41+a32);
  a32=(a54*a00);
  a32=(a03?a32:0);
  a32=(a03?a32:0);
  a41=(a41+a32);
  a32=(a56*a00);
  a41=(a41+a32);
  a32=(a47*a21);
  a41=(a41+a32);
  a50=(a50*a21);
  a41=(a41-a50);
  a50=(a57*a00);
  a50=(-a50);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a41=(a41+a50);
  a50=(a58*a00);
  a41=(a41-a50);
  a52=(a52*a25);
  a52=(-a52);
  a52=(a03?a52:0);
  a41=(a41+a52);
  a52=(a47*a25);
  a41=(a41-a52);
  a31=(a31+a41);
  a52=(a31/a42);
  if (res[1]!=0) res[1][8]=a52;
  a55=(a55*a10);
  a54=(a44*a54);
  a54=(a03?a54:0);
  a54=(a03?a54:0);
  a52=(a44*a56);
  a54=(a54+a52);
  a56=(a56*a04);
  a56=(a03?a56:0);
  a54=(a54+a56);
  a45=(a05*a45);
  a45=(a00*a45);
  a56=(a45*a21);
  a56=(a03?a56:0);
  a56=(a03?a56:0);
  a56=(a03?a56:0);
  a54=(a54+a56);
  a57=(a57*a44);
  a57=(-a57);
  a57=(a03?a57:0);
  a57=(a03?a57:0);
  a54=(a54+a57);
  a57=(a58*a44);
  a54=(a54-a57);
  a58=(a58*a04);
  a58=(-a58);
  a58=(a03?a58:0);
  a54=(a54+a58);
  a45=(a25*a45);
  a45=(-a45);
  a45=(a03?a45:0);
  a45=(a03?a45:0);
  a45=(a03?a45:0);
  a54=(a54+a45);
  a55=(a55-a54);
  a45=(a55/a42);
  if (res[1]!=0) res[1][9]=a45;
  if (res[1]!=0) res[1][10]=a36;
  a26=(a39*a26);
  a45=(a35*a25);
  a58=(a05*a28);
  a04=(a58*a21);
  a45=(a45+a04);
  a45=(a03?a45:0);
  a04=(a39*a44);
  a57=(a04*a21);
  a45=(a45+a57);
  a57=(a35*a21);
  a57=(-a57);
  a57=(a03?a57:0);
  a45=(a45+a57);
  a58=(a25*a58);
  a58=(-a58);
  a58=(a03?a58:0);
  a45=(a45+a58);
  a25=(a25*a04);
  a45=(a45-a25);
  a26=(a26-a45);
  a25=(a26/a42);
  a25=(-a25);
  if (res[1]!=0) res[1][11]=a25;
  a20=(-a20);
  a25=sin(a20);
  a25=(a14*a25);
  a25=(a00+a25);
  a23=(-a23);
  a04=sin(a23);
  a04=(a22*a04);
  a25=(a25-a04);
  a35=(a35*a25);
  a35=(-a35);
  a35=(a03?a35:0);
  a35=(a35+a41);
  a41=(a35/a42);
  if (res[1]!=0) res[1][12]=a41;
  a48=(a48*a25);
  a48=(a48-a54);
  a54=(a48/a42);
  if (res[1]!=0) res[1][13]=a54;
  a54=(a51*a25);
  a41=(a54/a42);
  if (res[1]!=0) res[1][14]=a41;
  a47=(a47*a25);
  a47=(a47-a45);
  a45=(a47/a42);
  a45=(-a45);
  if (res[1]!=0) res[1][15]=a45;
  a45=arg[0]? arg[0][10] : 0;
  a41=arg[5]? arg[5][0] : 0;
  a04=arg[0]? arg[0][9] : 0;
  a58=arg[0]? arg[0][7] : 0;
  a15=(a19-a15);
  a58=(a58-a15);
  a58=(a58-a09);
  a57=arg[0]? arg[0][8] : 0;
  a57=(a58-a57);
  a56=arg[3]? arg[3][0] : 0;
  a57=(a57*a56);
  a04=(a04?a57:0);
  a41=(a41+a04);
  a04=casadi_fmax(a36,a41);
  a45=(a45?a04:0);
  a04=arg[0]? arg[0][11] : 0;
  a04=(a04?a41:0);
  a45=(a45+a04);
  if (res[2]!=0) res[2][0]=a45;
  a04=-1.5707963267948966e+00;
  a02=(a02?a04:0);
  a05=acos(a05);
  a05=(-a05);
  a03=(a03?a05:0);
  a02=(a02+a03);
  a03=(-a02);
  if (res[3]!=0) res[3][0]=a03;
  if (res[4]!=0) res[4][0]=a43;
  a43=(-a06);
  if (res[4]!=0) res[4][1]=a43;
  if (res[4]!=0) res[4][2]=a20;
  if (res[4]!=0) res[4][3]=a23;
  if (res[5]!=0) res[5][0]=a58;
  if (res[6]!=0) res[6][0]=a36;
  if (res[6]!=0) res[6][1]=a00;
  a06=cos(a06);
  a06=(a16*a06);
  a06=(a28-a06);
  if (res[6]!=0) res[6][2]=a06;
  a09=sin(a09);
  a27=(a27*a09);
  a27=(a00-a27);
  a17=(a17+a27);
  if (res[6]!=0) res[6][3]=a17;
  a17=arg[0]? arg[0][12] : 0;
  a09=(a17-a19);
  a58=cos(a09);
  a58=(a22*a58);
  a58=(a28-a58);
  a23=cos(a15);
  a23=(a14*a23);
  a23=(a58+a23);
  if (res[6]!=0) res[6][4]=a23;
  a09=sin(a09);
  a09=(a22*a09);
  a09=(a27+a09);
  a15=sin(a15);
  a14=(a14*a15);
  a14=(a09+a14);
  if (res[6]!=0) res[6][5]=a14;
  if (res[6]!=0) res[6][6]=a58;
  if (res[6]!=0) res[6][7]=a09;
  if (res[6]!=0) res[6][8]=a28;
  if (res[6]!=0) res[6][9]=a27;
  a27=3.1415926535897931e+00;
  a27=(a27+a08);
  a27=(a27-a07);
  if (res[7]!=0) res[7][0]=a27;
  a19=(a19+a17);
  a19=(-a19);
  if (res[7]!=0) res[7][1]=a19;
  a03=sin(a03);
  a19=(-a03);
  if (res[8]!=0) res[8][0]=a19;
  a02=cos(a02);
  if (res[8]!=0) res[8][1]=a02;
  a19=(a02*a00);
  a19=(a19+a44);
  a44=(a03*a19);
  a17=(a03*a00);
  a28=(a28-a17);
  a17=(a02*a28);
  a44=(a44+a17);
  a44=(-a44);
  if (res[8]!=0) res[8][2]=a44;
  if (res[8]!=0) res[8][3]=a36;
  if (res[8]!=0) res[8][4]=a36;
  if (res[8]!=0) res[8][5]=a38;
  a16=(a16*a11);
  a11=(-a16);
  if (res[8]!=0) res[8][6]=a11;
  if (res[8]!=0) res[8][7]=a36;
  if (res[8]!=0) res[8][8]=a36;
  if (res[8]!=0) res[8][9]=a38;
  if (res[8]!=0) res[8][10]=a36;
  a11=(a24*a22);
  a44=(a11-a21);
  if (res[8]!=0) res[8][11]=a44;
  if (res[8]!=0) res[8][12]=a02;
  if (res[8]!=0) res[8][13]=a03;
  a03=(a03*a28);
  a02=(a02*a19);
  a03=(a03-a02);
  a03=(-a03);
  if (res[8]!=0) res[8][14]=a03;
  if (res[8]!=0) res[8][15]=a36;
  if (res[8]!=0) res[8][16]=a38;
  if (res[8]!=0) res[8][17]=a36;
  if (res[8]!=0) res[8][18]=a10;
  if (res[8]!=0) res[8][19]=a36;
  if (res[8]!=0) res[8][20]=a38;
  if (res[8]!=0) res[8][21]=a36;
  if (res[8]!=0) res[8][22]=a36;
  if (res[8]!=0) res[8][23]=a25;
  if (res[9]!=0) res[9][0]=a36;
  a25=arg[0]? arg[0][13] : 0;
  if (res[9]!=0) res[9][1]=a25;
  a16=(a16*a29);
  a16=(a45-a16);
  a16=(a16-a30);
  if (res[9]!=0) res[9][2]=a16;
  a24=(a24*a37);
  a24=(a24*a22);
  a22=arg[0]? arg[0][14] : 0;
  a45=(a45+a22);
  a21=(a21-a11);
  a29=(a29*a21);
  a45=(a45+a29);
  a24=(a24-a45);
  if (res[9]!=0) res[9][3]=a24;
  if (res[10]!=0) res[10][0]=a01;
  a24=(-a18);
  if (res[10]!=0) res[10][1]=a24;
  a39=casadi_fabs(a39);
  a00=(a00*a39);
  a23=(a00-a23);
  a23=(-a23);
  if (res[11]!=0) res[11][0]=a23;
  a00=(a00-a06);
  a00=(-a00);
  if (res[11]!=0) res[11][1]=a00;
  a01=casadi_fabs(a01);
  a01=(a01<=a38);
  a01=(!a01);
  a01=(a01?a38:0);
  a18=casadi_fabs(a18);
  a18=(a18<=a38);
  a18=(!a18);
  a06=2.;
  a18=(a18?a06:0);
  a01=(a01+a18);
  a18=64.;
  a00=(a36<=a00);
  a23=(a36<=a23);
  a23=(a23?a38:0);
  a00=(a00?a23:0);
  a00=(a38-a00);
  a18=(a18*a00);
  a01=(a01+a18);
  a18=128.;
  a36=(a42!=a36);
  a42=casadi_fabs(a42);
  a00=casadi_inf;
  a42=(a42<a00);
  a47=casadi_fabs(a47);
  a47=(a47<a00);
  a54=casadi_fabs(a54);
  a54=(a54<a00);
  a48=casadi_fabs(a48);
  a48=(a48<a00);
  a35=casadi_fabs(a35);
  a35=(a35<a00);
  a26=casadi_fabs(a26);
  a26=(a26<a00);
  a55=casadi_fabs(a55);
  a55=(a55<a00);
  a31=casadi_fabs(a31);
  a31=(a31<a00);
  a46=casadi_fabs(a46);
  a46=(a46<a00);
  a51=casadi_fabs(a51);
  a51=(a51<a00);
  a13=casadi_fabs(a13);
  a13=(a13<a00);
  a34=casadi_fabs(a34);
  a34=(a34<a00);
  a33=casadi_fabs(a33);
  a33=(a33<a00);
  a49=casadi_fabs(a49);
  a49=(a49<a00);
  a53=casadi_fabs(a53);
  a53=(a53<a00);
  a12=casadi_fabs(a12);
  a12=(a12<a00);
  a12=(a12?a38:0);
  a53=(a53?a12:0);
  a49=(a49?a53:0);
  a33=(a33?a49:0);
  a34=(a34?a33:0);
  a13=(a13?a34:0);
  a51=(a51?a13:0);
  a46=(a46?a51:0);
  a31=(a31?a46:0);
  a55=(a55?a31:0);
  a26=(a26?a55:0);
  a35=(a35?a26:0);
  a48=(a48?a35:0);
  a54=(a54?a48:0);
  a47=(a47?a54:0);
  a42=(a42?a47:0);
  a36=(a36?a42:0);
  a38=(a38-a36);
  a18=(a18*a38);
  a01=(a01+a18);
  a18=arg[0]? arg[0][15] : 0;
  a01=(a01+a18);
  if (res[12]!=0) res[12][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f76(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_A_rocker_forward:(c[16x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f77(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f77(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s36;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_A_rocker_forward:(c[16x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f78(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f78(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s41;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_rocker_forward_consts:(geom[7],loads[3],spring[2])->(c[16]) */
static int casadi_f79(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[1]? arg[1][0] : 0;
  a03=3.;
  a04=arg[1]? arg[1][1] : 0;
  a06=(a03*a04);
  a06=(a05+a06);
  if (res[0]!=0) res[0][2]=a06;
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[0]? arg[0][6] : 0;
  a09=cos(a08);
  a09=(a07*a09);
  a09=(a06-a09);
  a10=casadi_sq(a09);
  a11=sin(a08);
  a12=casadi_sq(a11);
  a13=casadi_sq(a07);
  a12=(a12*a13);
  a10=(a10+a12);
  a10=sqrt(a10);
  if (res[0]!=0) res[0][3]=a10;
  a11=(a11*a07);
  a11=atan2(a11,a09);
  if (res[0]!=0) res[0][4]=a11;
  a09=arg[1]? arg[1][2] : 0;
  a10=(a05*a09);
  if (res[0]!=0) res[0][5]=a10;
  a10=arg[0]? arg[0][4] : 0;
  a10=casadi_sq(a10);
  if (res[0]!=0) res[0][6]=a10;
  a10=-3.1415926535897931e+00;
  a12=(a08+a10);
  if (res[0]!=0) res[0][7]=a12;
  a10=(a08+a10);
  a12=sin(a02);
  a12=(a12*a01);
  a12=(-a12);
  a13=cos(a02);
  a13=(a01*a13);
  a00=(a00-a13);
  a12=atan2(a12,a00);
  a02=(a12-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a08);
  a02=(a07*a02);
  a06=(a06-a02);
  a02=casadi_sq(a06);
  a00=sin(a08);
  a13=casadi_sq(a00);
  a14=casadi_sq(a07);
  a13=(a13*a14);
  a02=(a02+a13);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a07);
  a00=atan2(a00,a06);
  a01=(a01-a00);
  a10=(a10-a01);
  a10=(a10-a12);
  if (res[0]!=0) res[0][8]=a10;
  a12=arg[2]? arg[2][0] : 0;
  a01=0.;
  a00=(a12==a01);
  a00=(!a00);
  if (res[0]!=0) res[0][9]=a00;
  a00=arg[2]? arg[2][1] : 0;
  a00=(a01<a00);
  if (res[0]!=0) res[0][10]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][11]=a00;
  a11=(a11+a08);
  if (res[0]!=0) res[0][12]=a11;
  a03=(a03*a04);
  a03=(a05+a03);
  if (res[0]!=0) res[0][13]=a03;
  a05=(a05*a09);
  if (res[0]!=0) res[0][14]=a05;
  a05=256.;
  a09=1.;
  a12=(a12==a01);
  a01=(a12?a09:0);
  a12=(!a12);
  a10=casadi_fabs(a10);
  a03=casadi_inf;
  a10=(a10<a03);
  a10=(a10?a09:0);
  a12=(a12?a10:0);
  a01=(a01+a12);
  a09=(a09-a01);
  a05=(a05*a09);
  if (res[0]!=0) res[0][15]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f79(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_rocker_forward:(c[14],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f80(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57;
  a00=arg[5]? arg[5][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a01=(a00/a01);
  a02=casadi_fabs(a01);
  a03=1.;
  a02=(a02<=a03);
  a02=(!a02);
  a02=(a02?a03:0);
  a04=arg[1]? arg[1][1] : 0;
  a05=arg[0]? arg[0][1] : 0;
  a01=(-a01);
  a01=asin(a01);
  a05=(a05+a01);
  a01=arg[1]? arg[1][5] : 0;
  a06=(a05-a01);
  a07=sin(a06);
  a07=(a04*a07);
  a08=arg[0]? arg[0][2] : 0;
  a07=(a07/a08);
  a08=casadi_fabs(a07);
  a08=(a08<=a03);
  a08=(!a08);
  a09=2.;
  a08=(a08?a09:0);
  a02=(a02+a08);
  a08=64.;
  a09=0.;
  a10=arg[1]? arg[1][4] : 0;
  a11=(a10<=a00);
  a12=(a11?a03:0);
  a11=(!a11);
  a00=(a10-a00);
  a13=casadi_sq(a00);
  a14=arg[0]? arg[0][3] : 0;
  a13=(a13/a14);
  a13=(a03-a13);
  a13=sqrt(a13);
  a13=(a11?a13:0);
  a12=(a12+a13);
  a13=casadi_fabs(a12);
  a13=(a10*a13);
  a14=arg[1]? arg[1][0] : 0;
  a15=cos(a05);
  a15=(a14*a15);
  a06=cos(a06);
  a06=(a04*a06);
  a06=(a15-a06);
  a06=(a13-a06);
  a06=(-a06);
  a06=(a09<=a06);
  a16=arg[1]? arg[1][3] : 0;
  a17=arg[0]? arg[0][4] : 0;
  a07=asin(a07);
  a17=(a17-a07);
  a17=cos(a17);
  a17=(a16*a17);
  a17=(a15-a17);
  a18=arg[1]? arg[1][2] : 0;
  a19=arg[0]? arg[0][5] : 0;
  a20=(a07-a19);
  a21=cos(a20);
  a21=(a18*a21);
  a17=(a17+a21);
  a13=(a13-a17);
  a13=(-a13);
  a13=(a09<=a13);
  a13=(a13?a03:0);
  a06=(a06?a13:0);
  a06=(a03-a06);
  a08=(a08*a06);
  a02=(a02+a08);
  a08=128.;
  a06=(a00/a10);
  a19=(a19-a07);
  a07=-3.1415926535897931e+00;
  a19=(a19+a07);
  a07=cos(a19);
  a07=(a18*a07);
  a13=arg[1]? arg[1][6] : 0;
  a13=(a19+a13);
  a17=cos(a13);
  a17=(a16*a17);
  a21=(a07-a17);
  a22=(a06*a21);
  a23=(a12*a10);
  a24=(a15-a23);
  a25=(a06*a24);
  a25=(a11?a25:0);
  a26=(-a05);
  a26=sin(a26);
  a14=(a14*a26);
  a26=(a11?a00:0);
  a26=(a14+a26);
  a27=(a12*a26);
  a25=(a25+a27);
  a25=(a22*a25);
  a25=(-a25);
  a25=(a11?a25:0);
  a27=(a12*a21);
  a01=(a01-a05);
  a28=cos(a01);
  a29=(a28*a04);
  a30=(a12*a29);
  a26=(a06*a26);
  a26=(a11?a26:0);
  a26=(a30+a26);
  a24=(a12*a24);
  a26=(a26-a24);
  a26=(a27*a26);
  a25=(a25+a26);
  a26=casadi_sq(a06);
  a24=(a28*a26);
  a24=(a24*a21);
  a24=(a24*a04);
  a24=(a11?a24:0);
  a24=(a11?a24:0);
  a25=(a25+a24);
  a24=(a25!=a09);
  a31=casadi_fabs(a25);
  a32=casadi_inf;
  a31=(a31<a32);
  a19=(-a19);
  a19=sin(a19);
  a18=(a18*a19);
  a18=(a10+a18);
  a13=(-a13);
  a13=sin(a13);
  a16=(a16*a13);
  a18=(a18-a16);
  a16=(a30*a18);
  a13=(a06*a29);
  a19=(a13*a17);
  a33=(a06*a15);
  a34=(a33*a07);
  a19=(a19+a34);
  a19=(a11?a19:0);
  a34=(a12*a14);
  a35=(a34*a07);
  a19=(a19+a35);
  a35=(a13*a07);
  a35=(-a35);
  a35=(a11?a35:0);
  a19=(a19+a35);
  a33=(a17*a33);
  a33=(-a33);
  a33=(a11?a33:0);
  a19=(a19+a33);
  a34=(a17*a34);
  a19=(a19-a34);
  a16=(a16-a19);
  a34=casadi_fabs(a16);
  a34=(a34<a32);
  a33=casadi_sq(a12);
  a35=(a12*a33);
  a35=(a10*a35);
  a36=(a26*a23);
  a37=(a11?a36:0);
  a37=(a11?a37:0);
  a37=(a35+a37);
  a38=(a26*a15);
  a39=(-a38);
  a39=(a11?a39:0);
  a39=(a11?a39:0);
  a37=(a37+a39);
  a39=(a33*a15);
  a37=(a37-a39);
  a40=(a26*a29);
  a40=(a11?a40:0);
  a40=(a11?a40:0);
  a37=(a37+a40);
  a40=(a33*a29);
  a37=(a37+a40);
  a40=(a37*a18);
  a41=casadi_fabs(a40);
  a41=(a41<a32);
  a38=(a11?a38:0);
  a38=(a11?a38:0);
  a38=(a38+a39);
  a38=(a38-a35);
  a36=(-a36);
  a36=(a11?a36:0);
  a36=(a11?a36:0);
  a38=(a38+a36);
  a36=(a38*a18);
  a39=(a26*a07);
  a42=(a14*a39);
  a42=(a11?a42:0);
  a42=(a11?a42:0);
  a43=(a33*a07);
  a44=(a14*a43);
  a42=(a42+a44);
  a44=(a43*a00);
  a44=(a11?a44:0);
  a42=(a42+a44);
  a44=(a06*a26);
  a44=(a10*a44);
  a45=(a44*a07);
  a45=(a11?a45:0);
  a45=(a11?a45:0);
  a45=(a11?a45:0);
  a42=(a42+a45);
  a26=(a26*a17);
  a45=(a26*a14);
  a45=(-a45);
  a45=(a11?a45:0);
  a45=(a11?a45:0);
  a42=(a42+a45);
  a33=(a33*a17);
  a45=(a33*a14);
  a42=(a42-a45);
  a00=(a33*a00);
  a00=(-a00);
  a00=(a11?a00:0);
  a42=(a42+a00);
  a44=(a17*a44);
  a44=(-a44);
  a44=(a11?a44:0);
  a44=(a11?a44:0);
  a44=(a11?a44:0);
  a42=(a42+a44);
  a36=(a36-a42);
  a44=casadi_fabs(a36);
  a44=(a44<a32);
  a18=(a13*a18);
  a18=(-a18);
  a18=(a11?a18:0);
  a00=(a12*a15);
  a45=(a00*a17);
  a14=(a06*a14);
  a46=(a14*a07);
  a46=(a11?a46:0);
  a45=(a45+a46);
  a46=(a39*a10);
  a46=(a11?a46:0);
  a46=(a11?a46:0);
  a45=(a45+a46);
  a46=(a43*a10);
  a45=(a45+a46);
  a46=(a30*a07);
  a45=(a45+a46);
  a00=(a00*a07);
  a45=(a45-a00);
  a00=(a26*a10);
  a00=(-a00);
  a00=(a11?a00:0);
  a00=(a11?a00:0);
  a45=(a45+a00);
  a00=(a33*a10);
  a45=(a45-a00);
  a14=(a14*a17);
  a14=(-a14);
  a14=(a11?a14:0);
  a45=(a45+a14);
  a14=(a30*a17);
  a45=(a45-a14);
  a18=(a18+a45);
  a14=casadi_fabs(a18);
  a14=(a14<a32);
  a01=sin(a01);
  a01=(a04*a01);
  a10=(a10+a01);
  a01=(a21*a10);
  a00=(a12*a01);
  a00=(a00-a19);
  a19=casadi_fabs(a00);
  a19=(a19<a32);
  a46=(a11?a39:0);
  a46=(a11?a46:0);
  a46=(a46+a43);
  a47=(-a26);
  a47=(a11?a47:0);
  a47=(a11?a47:0);
  a46=(a46+a47);
  a46=(a46-a33);
  a10=(a46*a10);
  a10=(a10-a42);
  a42=casadi_fabs(a10);
  a42=(a42<a32);
  a01=(a06*a01);
  a01=(-a01);
  a01=(a11?a01:0);
  a01=(a01+a45);
  a45=casadi_fabs(a01);
  a45=(a45<a32);
  a27=(a30-a27);
  a47=casadi_fabs(a27);
  a47=(a47<a32);
  a48=casadi_fabs(a37);
  a48=(a48<a32);
  a49=(a38-a46);
  a50=casadi_fabs(a49);
  a50=(a50<a32);
  a22=(a13-a22);
  a51=(-a22);
  a51=(a11?a51:0);
  a51=casadi_fabs(a51);
  a51=(a51<a32);
  a52=arg[2]? arg[2][1] : 0;
  a53=(a15*a52);
  a29=(a29*a52);
  a53=(a53+a29);
  a29=(a21*a53);
  a54=(a12*a29);
  a55=arg[0]? arg[0][6] : 0;
  a56=arg[2]? arg[2][0] : 0;
  a56=(a17*a56);
  a55=(a55-a56);
  a52=(a21*a52);
  a55=(a55+a52);
  a52=(a30*a55);
  a54=(a54+a52);
  a52=arg[0]? arg[0][7] : 0;
  a30=(a52*a30);
  a30=(a30*a21);
  a54=(a54-a30);
  a30=casadi_fabs(a54);
  a30=(a30<a32);
  a56=(a55*a37);
  a57=casadi_fabs(a56);
  a57=(a57<a32);
  a38=(a55*a38);
  a53=(a53*a46);
  a38=(a38+a53);
  a53=(a26*a23);
  a46=(a39*a15);
  a53=(a53+a46);
  a53=(a11?a53:0);
  a53=(a11?a53:0);
  a43=(a43*a15);
  a53=(a53+a43);
  a17=(a35*a17);
  a53=(a53+a17);
  a26=(a26*a15);
  a26=(-a26);
  a26=(a11?a26:0);
  a26=(a11?a26:0);
  a53=(a53+a26);
  a33=(a33*a15);
  a53=(a53-a33);
  a39=(a39*a23);
  a39=(-a39);
  a39=(a11?a39:0);
  a39=(a11?a39:0);
  a53=(a53+a39);
  a35=(a35*a07);
  a53=(a53-a35);
  a53=(a52*a53);
  a38=(a38-a53);
  a53=casadi_fabs(a38);
  a53=(a53<a32);
  a28=(a06*a28);
  a28=(a28*a52);
  a28=(a28*a21);
  a28=(a28*a04);
  a29=(a06*a29);
  a13=(a13*a55);
  a29=(a29+a13);
  a28=(a28-a29);
  a28=(a11?a28:0);
  a29=casadi_fabs(a28);
  a29=(a29<a32);
  a29=(a29?a03:0);
  a53=(a53?a29:0);
  a57=(a57?a53:0);
  a30=(a30?a57:0);
  a51=(a51?a30:0);
  a50=(a50?a51:0);
  a48=(a48?a50:0);
  a47=(a47?a48:0);
  a45=(a45?a47:0);
  a42=(a42?a45:0);
  a19=(a19?a42:0);
  a14=(a14?a19:0);
  a44=(a44?a14:0);
  a41=(a41?a44:0);
  a34=(a34?a41:0);
  a31=(a31?a34:0);
  a24=(a24?a31:0);
  a03=(a03-a24);
  a08=(a08*a03);
  a02=(a02+a08);
  a08=arg[0]? arg[0][8] : 0;
  a02=(a02+a08);
  a08=(a02==a09);
  a08=(!a08);
  a03=casadi_nan;
  a08=(a08?a03:0);
  a03=arg[0]? arg[0][12] : 0;
  a24=arg[6]? arg[6][0] : 0;
  a31=arg[0]? arg[0][11] : 0;
  a34=arg[0]? arg[0][9] : 0;
  a34=(a34-a20);
  a34=(a34-a05);
  a05=arg[0]? arg[0][10] : 0;
  a34=(a34-a05);
  a05=arg[3]? arg[3][0] : 0;
  a34=(a34*a05);
  a31=(a31?a34:0);
  a24=(a24+a31);
  a31=casadi_fmax(a09,a24);
  a03=(a03?a31:0);
  a31=arg[0]? arg[0][13] : 0;
  a31=(a31?a24:0);
  a03=(a03+a31);
  a27=(a27*a03);
  a31=arg[7]? arg[7][1] : 0;
  a00=(a00*a31);
  a27=(a27+a00);
  a00=arg[7]? arg[7][2] : 0;
  a16=(a16*a00);
  a27=(a27+a16);
  a54=(a54+a27);
  a54=(a54/a25);
  a54=(a08-a54);
  if (res[0]!=0) res[0][0]=a54;
  a27=(a31+a08);
  if (res[0]!=0) res[0][1]=a27;
  a16=(a00+a08);
  if (res[0]!=0) res[0][2]=a16;
  a22=(a22*a03);
  a22=(-a22);
  a22=(a11?a22:0);
  a01=(a01*a31);
  a22=(a22+a01);
  a18=(a18*a00);
  a22=(a22+a18);
  a28=(a28+a22);
  a28=(a28/a25);
  a28=(a28+a08);
  a22=(a06*a28);
  a22=(a11?a22:0);
  a18=(a12*a54);
  a22=(a22+a18);
  if (res[1]!=0) res[1][0]=a22;
  a49=(a49*a03);
  a10=(a10*a31);
  a49=(a49+a10);
  a36=(a36*a00);
  a49=(a49+a36);
  a38=(a38+a49);
  a38=(a38/a25);
  a38=(a38+a08);
  if (res[1]!=0) res[1][1]=a38;
  a37=(a37*a03);
  a40=(a40*a00);
  a37=(a37+a40);
  a56=(a56+a37);
  a56=(a56/a25);
  a56=(a56+a08);
  if (res[1]!=0) res[1][2]=a56;
  a06=(a06*a54);
  a11=(a11?a06:0);
  a12=(a28*a12);
  a11=(a11-a12);
  a11=(-a11);
  if (res[2]!=0) res[2][0]=a11;
  if (res[3]!=0) res[3][0]=a03;
  a03=arg[8]? arg[8][0] : 0;
  a11=(a28*a03);
  a54=casadi_fabs(a54);
  a11=(a11-a54);
  if (res[4]!=0) res[4][0]=a11;
  if (res[4]!=0) res[4][1]=a28;
  a54=(a38<=a09);
  a54=(!a54);
  a12=arg[4]? arg[4][0] : 0;
  a06=(a38*a03);
  a06=(a12+a06);
  a54=(a54?a06:0);
  a27=casadi_fabs(a27);
  a54=(a54-a27);
  if (res[4]!=0) res[4][2]=a54;
  if (res[4]!=0) res[4][3]=a38;
  a09=(a56<=a09);
  a09=(!a09);
  a03=(a56*a03);
  a12=(a12+a03);
  a09=(a09?a12:0);
  a16=casadi_fabs(a16);
  a09=(a09-a16);
  if (res[4]!=0) res[4][4]=a09;
  if (res[4]!=0) res[4][5]=a56;
  a11=casadi_fmin(a11,a28);
  a11=casadi_fmin(a11,a54);
  a11=casadi_fmin(a11,a38);
  a11=casadi_fmin(a11,a09);
  a11=casadi_fmin(a11,a56);
  a11=(a11+a08);
  if (res[5]!=0) res[5][0]=a11;
  if (res[6]!=0) res[6][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f80(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_A_rocker_forward:(c[14x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f81(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=14;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f81(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 58;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 58*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_A_rocker_forward:(c[14x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f82(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=14;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f82(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 58;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 58*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[14]) */
static int casadi_f83(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[0]? arg[0][4] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][3]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  a06=(a08+a04);
  if (res[0]!=0) res[0][4]=a06;
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[1]? arg[1][0] : 0;
  a06=arg[1]? arg[1][2] : 0;
  a06=(a08*a06);
  if (res[0]!=0) res[0][6]=a06;
  a06=3.;
  a07=arg[1]? arg[1][1] : 0;
  a06=(a06*a07);
  a08=(a08+a06);
  if (res[0]!=0) res[0][7]=a08;
  a08=256.;
  a06=1.;
  a07=arg[2]? arg[2][0] : 0;
  a09=0.;
  a10=(a07==a09);
  a11=(a10?a06:0);
  a10=(!a10);
  a12=-3.1415926535897931e+00;
  a13=(a04+a12);
  a14=sin(a02);
  a14=(a14*a01);
  a14=(-a14);
  a15=cos(a02);
  a15=(a01*a15);
  a00=(a00-a15);
  a14=atan2(a14,a00);
  a02=(a14-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a00=sin(a04);
  a15=casadi_sq(a00);
  a16=casadi_sq(a03);
  a15=(a15*a16);
  a02=(a02+a15);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a03);
  a00=atan2(a00,a05);
  a01=(a01-a00);
  a13=(a13-a01);
  a13=(a13-a14);
  a14=casadi_fabs(a13);
  a01=casadi_inf;
  a14=(a14<a01);
  a14=(a14?a06:0);
  a10=(a10?a14:0);
  a11=(a11+a10);
  a06=(a06-a11);
  a08=(a08*a06);
  if (res[0]!=0) res[0][8]=a08;
  a04=(a04+a12);
  if (res[0]!=0) res[0][9]=a04;
  if (res[0]!=0) res[0][10]=a13;
  a07=(a07==a09);
  a07=(!a07);
  if (res[0]!=0) res[0][11]=a07;
  a07=arg[2]? arg[2][1] : 0;
  a09=(a09<a07);
  if (res[0]!=0) res[0][12]=a09;
  a09=(!a09);
  if (res[0]!=0) res[0][13]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f83(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


